# verlet is an integrator, not an interaction.
scenario: wrong_plugin_kind
domain: { kind: free }
interactions:
  vdw: {}
  verlet: { dt: 1e-11 }
