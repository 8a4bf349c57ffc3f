# The 3D quick start: 440 spheres at phi = 0.30 in a 1.2 um x 0.8 um x 0.8 um
# shear cell (periodic in x and z, walls at y = 0 and y = 0.8 um), sheared at
# G = 4.5e5 s^-1: a lag phase of about 1e-5 s, then growth, and n_p levels off
# near 3.4e-5 s (t_c = 1.4e-5 s). All the paper's force plug-ins plus
# twisting. Placed with min_gap 3 nm, beyond the double layer's barrier
# (0.67 nm), so that no pair starts inside it. About a minute on 2 cores;
# docs/results.md has its numbers.
scenario: quickstart_3d
seed: 11
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_3d, L: 1.2e-6, H: 0.8e-6, W: 0.8e-6, phi: 0.30, G: 4.5e5, min_gap: 3e-9 }
interactions:
  vdw:                { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:                { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted:        {}
  normal_dissipation: { alpha_f: 0.34 }
  sliding:            { mu_f: 0.3 }
  rolling:            { theta_crit: 0.01 }
  twisting:           { mu_f: 0.3 }
  hydration_wall:     { F0: 2e8, delta0: 3e-10 }
  stokes_drag:        {}
  fluid_torque:       {}
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 4e-5, sample_dt: 2e-7 }
