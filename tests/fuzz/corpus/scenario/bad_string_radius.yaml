# The radius must be a number.
scenario: string_radius
material: { R_p: abc }
domain: { kind: free }
interactions: { vdw: {} }
