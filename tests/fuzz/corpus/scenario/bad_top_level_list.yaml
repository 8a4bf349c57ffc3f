# The top level is a mapping of sections, not a list.
- scenario: top_level_list
- domain: { kind: free }
