# A quick start: 300 particles at phi = 0.40 in a 3.43 um x 1.71 um shear cell,
# sheared hard enough (G = 6e5 s^-1, Pe = 172) to coagulate within 4e-5 s of
# simulated time, with a lag phase first (about 10 s on 2 cores). All nine
# force plug-ins. scripts/quickstart runs it and draws the pictures.
scenario: quickstart
seed: 11
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 3.43e-6, phi: 0.40, G: 6.0e5, min_gap: 1e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 4e-5, sample_dt: 2e-7 }
