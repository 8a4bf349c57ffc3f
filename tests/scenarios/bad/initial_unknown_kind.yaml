# initial.kind is random, file or seeded.
scenario: initial_unknown_kind
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.2 }
interactions: {}
initial: { kind: lattice }
