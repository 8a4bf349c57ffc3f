# A scenario file holds one YAML document.
scenario: first
domain: { kind: free }
interactions: { vdw: {} }
---
scenario: second
