# An area fraction beyond what random placement can reach.
scenario: phi_out_of_range
domain:
  kind: shear_cell_2d
  phi: 0.75
interactions: { vdw: {} }
