# Sliding friction acts in contact, which only a contact model defines.
scenario: contact_without_jkr
domain: { kind: free }
interactions:
  vdw: {}
  sliding: { mu_f: 0.3 }
