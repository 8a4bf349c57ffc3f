# normal_dissipation takes alpha_f or restitution, not both.
scenario: alpha_and_restitution
domain: { kind: free }
interactions:
  vdw: {}
  jkr_shifted: {}
  normal_dissipation: { alpha_f: 0.34, restitution: 0.5 }
