# A section left empty.
scenario: null_domain
domain:
interactions: { vdw: {} }
