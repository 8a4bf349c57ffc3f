# There is no 'euler' integrator.
scenario: unknown_integrator
domain: { kind: free }
interactions: { vdw: {} }
integrator:
  kind: euler
  dt: 1e-11
