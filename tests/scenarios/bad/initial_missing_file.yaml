# The configuration file does not exist (beside this file or in the working directory).
scenario: initial_missing_file
domain: { kind: shear_cell_2d, L: 1.5e-6, phi: 0.2 }
interactions: {}
initial: { kind: file, file: no_such_start.h5 }
