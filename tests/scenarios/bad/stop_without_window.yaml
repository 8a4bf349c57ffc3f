# A plateau stop without the window over which n_p must have levelled off.
scenario: stop_without_window
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.4, G: 1.0e6 }
interactions: {}
run:
  t_end: 1e-6
  stop: { plateau_tolerance: 0.05 }
