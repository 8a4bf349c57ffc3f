# The scenario's name is required.
domain: { kind: free }
interactions: { vdw: {} }
