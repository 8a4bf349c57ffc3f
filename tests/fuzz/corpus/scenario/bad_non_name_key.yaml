# A key must be a name, not a list.
scenario: non_name_key
domain: { kind: free }
interactions: { vdw: {} }
material:
  [R_p, E]: 1
