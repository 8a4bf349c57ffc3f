# A run length in strain units where nothing shears the fluid.
scenario: strain_end_without_shear
domain: { kind: free, h0: 250e-9 }
interactions: {}
run:
  strain_end: 30
