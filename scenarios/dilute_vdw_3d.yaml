# The dilute limit in 3D (MODEL.md §8): 1935 spheres at phi = 0.02 in bulk
# shear (lees_edwards_3d, G = 4e5 s^-1), van der Waals attraction only (no
# double layer), placed at least 30 nm apart (the vdW cutoff). The rate at
# which singles pair up, against Smoluchowski's k11^t, is the capture
# efficiency that scripts/two_body_capture computes from the two-body
# trajectories (docs/results.md compares them).
scenario: dilute_vdw_3d
seed: 22
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: lees_edwards_3d, L: 3.7e-6, H: 3.7e-6, W: 3.7e-6, phi: 0.02, G: 4.0e5, min_gap: 30e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  twisting:           { mu_f: 0.3 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 1.5e-5, sample_dt: 5e-8 }
