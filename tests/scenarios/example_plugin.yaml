# The out-of-tree example plug-in (examples/example_force) beside vdw. Where its
# library lies depends on the build, so the path comes on the command line, and
# loading it (it runs code) takes consent:
#   coagulum force-curve tests/scenarios/example_plugin.yaml \
#     --set 'plugins=[build/libexample_force.so]' --plugin-dir build
# (a scenario of your own would list it here: plugins: [path/to/libexample_force.so]).
scenario: example_plugin
domain: { kind: free }
interactions:
  vdw: { A_H: 1.3e-20, h_cut: 30e-9 }
  example_exponential: { B: 2e-20, lambda: 1e-9, h_cut: 20e-9 }
