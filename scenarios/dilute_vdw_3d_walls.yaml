# The dilute scene of dilute_vdw_3d.yaml between walls (shear_cell_3d: walls
# at y = 0 and y = H, periodic x and z): the same phi, G, forces and cross
# section L x W, 0.7 um taller so that the band 0.35 um <= y <= 4.05 um, as
# high as the Lees-Edwards cell and more than 2 R_p + 30 nm from either wall,
# holds the same volume. The pairing rate inside that band
# (scripts/pairing_rate --y-band 0.35e-6 4.05e-6) is the bulk rate the
# Lees-Edwards cell measures (docs/results.md compares them).
scenario: dilute_vdw_3d_walls
seed: 22
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_3d, L: 3.7e-6, H: 4.4e-6, W: 3.7e-6, phi: 0.02, G: 4.0e5, min_gap: 30e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  twisting:           { mu_f: 0.3 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 1.5e-5, sample_dt: 5e-8 }
