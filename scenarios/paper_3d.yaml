# The paper's parameters in a 3D cell: 10013 spheres at phi = 0.40 in a
# 3.2 um x 1.6 um x 2.56 um shear cell (periodic in x and z, walls at y = 0
# and y = 1.6 um) at G = 6.4e4 s^-1, all the paper's force plug-ins plus
# twisting, at the parameters of MODEL.md §1. It steps as scenarios/paper_fig3.yaml
# does: drag: gjf at 1e-9 s, refined to as little as 1.25e-10 s where the state
# needs it (docs/accuracy.md). A millisecond is at least 1e6 steps of 1e4
# particles: a long run (docs/results.md gives the measured cost); run it with
# checkpoints and --resume, or shorten run.t_end.
scenario: paper_3d
seed: 1
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_3d, L: 3.2e-6, H: 1.6e-6, W: 2.56e-6, phi: 0.40, G: 6.4e4, min_gap: 3e-9 }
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
integrator: { kind: verlet, dt: 1e-9, drag: gjf, refine: 3 }
run:        { t_end: 1e-3, sample_dt: 4e-8 }
