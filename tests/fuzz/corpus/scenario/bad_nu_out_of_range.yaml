# Poisson's ratio of an isotropic solid lies in (-1, 0.5).
scenario: nu_out_of_range
material: { R_p: 50e-9, nu: 0.5 }
domain: { kind: free }
interactions: { vdw: {} }
