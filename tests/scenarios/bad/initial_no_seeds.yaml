# kind seeded with no seed aggregates asked for.
scenario: initial_no_seeds
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.2 }
interactions: {}
initial: { kind: seeded, shape: chain }
