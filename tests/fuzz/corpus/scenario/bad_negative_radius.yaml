# A radius is positive.
scenario: negative_radius
material:
  R_p: -50e-9
domain: { kind: free }
interactions: { vdw: {} }
