# Two independent problems; both are reported.
scenario: two_errors
material: { R_p: 0 }
domain: { kind: free }
interactions: { vdw: {} }
run: { t_end: 1e-6, sample_step: 1e-8 }
