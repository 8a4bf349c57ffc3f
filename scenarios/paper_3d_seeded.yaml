# The paper's parameters in a 3D cell (scenarios/paper_3d.yaml: 10013 spheres
# at phi = 0.40, G = 6.4e4 s^-1, psi0 = -40 mV, every plug-in plus twisting)
# started with seeds, as the paper suggests for its low shear rates ("an
# initial configuration with seeds (doublets or triplets)"). 50 doublets and
# 50 triplets hold 250 of the 10013 spheres (2.5 %, as in
# scenarios/paper_fig3_seeded.yaml), one seed per ~0.13 um^3, about 10 R_p
# apart on average. The seeds are part of the N that domain.phi gives; the
# rest are packed at random around them (docs/scenarios.md, `initial`).
scenario: paper_3d_seeded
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
initial:    { kind: seeded, doublets: 50, triplets: 50, shape: compact }
integrator: { kind: verlet, dt: 1e-9, drag: gjf, refine: 3 }
run:        { t_end: 1e-3, sample_dt: 4e-8 }
