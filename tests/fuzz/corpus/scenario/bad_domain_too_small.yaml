# A shear cell whose height L/2 cannot hold one particle of the default radius.
scenario: domain_too_small
domain: { kind: shear_cell_2d, L: 100e-9 }
interactions: { vdw: {} }
