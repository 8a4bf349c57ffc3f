# doublets belong to kind seeded, not to kind file (and a .yaml file is no configuration).
scenario: initial_key_of_other_kind
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.2 }
interactions: {}
initial:
  kind: file
  file: ../example_plugin.yaml
  doublets: 3
