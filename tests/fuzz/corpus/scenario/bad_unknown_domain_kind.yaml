# There is no 'box' domain.
scenario: unknown_domain_kind
domain: { kind: box, L: 1e-6 }
interactions: { vdw: {} }
