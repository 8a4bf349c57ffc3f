# One Young's modulus, not a list of them.
scenario: list_for_number
material:
  R_p: 50e-9
  E: [40e6, 50e6]
domain: { kind: free }
interactions: { vdw: {} }
