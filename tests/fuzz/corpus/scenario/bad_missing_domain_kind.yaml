# A domain must say which kind it is.
scenario: missing_domain_kind
domain:
  h0: 250e-9
interactions: { vdw: {} }
