# The base scenario of the sweep tests (tests/test_sweep.cpp): 57 particles in
# a 1.5 um x 0.75 um shear cell, all nine force plug-ins, a weak double layer so
# that doublets form within the 400 steps; a run takes well under a second.
scenario: sweep_tiny
seed: 3
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 1.5e-6, phi: 0.40, G: 1.0e6, min_gap: 1e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.010, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:      { t_end: 4e-8, sample_dt: 2e-9, checkpoint_every: 4 }
