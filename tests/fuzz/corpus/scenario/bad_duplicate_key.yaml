# vdw given twice would compose two van der Waals terms.
scenario: duplicate_key
domain: { kind: free }
interactions:
  vdw: { A_H: 1.3e-20 }
  vdw: { A_H: 2.6e-20 }
