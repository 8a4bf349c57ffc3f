# A plug-in library that does not exist stops the load.
scenario: missing_library
plugins:
  - no_such_dir/libno_such_plugin.so
domain: { kind: free }
interactions: { vdw: {} }
