# edl's surface potential is psi0, not psi_0.
scenario: unknown_key
domain: { kind: free }
interactions:
  vdw: {}
  edl: { psi_0: -0.04, kappa_inv: 1e-9 }
