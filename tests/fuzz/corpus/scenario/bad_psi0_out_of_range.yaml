# psi0 is in volts: -40 mV is -0.040, not -40.
scenario: psi0_out_of_range
domain: { kind: free }
interactions:
  vdw: {}
  edl:
    psi0: -40
