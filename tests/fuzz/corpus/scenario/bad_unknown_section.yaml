# 'matrial' is a misspelt 'material'.
scenario: unknown_section
domain: { kind: free }
interactions: { vdw: {} }
matrial: { R_p: 50e-9 }
