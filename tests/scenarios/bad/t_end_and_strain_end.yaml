# The run's length given twice: in seconds and in strain units.
scenario: t_end_and_strain_end
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.4, G: 1.0e6 }
interactions: {}
run:
  t_end: 1e-6
  strain_end: 30
