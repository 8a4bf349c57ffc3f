# A flow mapping that is never closed.
scenario: syntax_error
material: { R_p: 50e-9, rho_p: 1050
fluid: { eta_F: 1.0e-3 }
domain: { kind: free }
interactions: { vdw: {} }
