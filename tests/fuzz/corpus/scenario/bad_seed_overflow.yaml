# The seed is a 64-bit unsigned integer.
scenario: seed_overflow
seed: 99999999999999999999999
domain: { kind: free }
interactions: { vdw: {} }
