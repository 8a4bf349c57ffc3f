# 'vdv' is a misspelt 'vdw'.
scenario: unknown_plugin
domain: { kind: free }
interactions:
  vdw: {}
  vdv: { A_H: 1.3e-20 }
