# scenarios/paper_fig3_brownian.yaml (the paper's Figure 3 run with Brownian
# motion) started with seeds, as the paper suggests for its low shear rates:
# 20 doublets and 20 triplets bonded at the primary minimum (100 of the
# N = 3979 particles, as in scenarios/paper_fig3_seeded.yaml, whose comment says
# why that many), the rest placed at random around them.
scenario: paper_fig3_brownian_seeded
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
  brownian:           {}
initial:    { kind: seeded, doublets: 20, triplets: 20, shape: compact }
integrator: { kind: verlet, drag: exact, dt: 2e-10, max_dt_omega: 1.5 }
# The run in strain units (G t): 64 = 1 ms at G = 6.4e4 s^-1, sampled every
# 2.56e-3 (4e-8 s), so that a sweep over G shears every run equally.
run:        { strain_end: 64, sample_strain: 2.56e-3 }
