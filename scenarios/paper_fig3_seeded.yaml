# The paper's Figure 3 run (scenarios/paper_fig3.yaml: phi = 0.40, G = 6.4e4 s^-1,
# psi0 = -40 mV) started with seeds, as the paper suggests for its low shear
# rates ("an initial configuration with seeds (doublets or triplets)").
# 20 doublets and 20 triplets: 100 of the N = 3979 particles (2.5 %), one seed
# per ~2 um^2, about 14 R_p apart on average, so that each seed grows on its
# own at first; n_p(0) = 100 stays below the lag line's 5 % of any plateau of
# n_p above 2000, so that t_c is still found from the lag and growth lines.
# The seeds are part of the N that domain.phi gives; the rest are placed at
# random around them (docs/scenarios.md, `initial`).
scenario: paper_fig3_seeded
seed: 1
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 12.5e-6, phi: 0.40, G: 6.4e4, min_gap: 1e-9 }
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
initial:    { kind: seeded, doublets: 20, triplets: 20, shape: compact }
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 1e-3, sample_dt: 4e-8 }
