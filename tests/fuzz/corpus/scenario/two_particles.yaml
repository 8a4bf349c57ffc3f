# Two particles approaching head-on in free space (MODEL.md §6, the paper's
# Figure 2). No fluid terms: drag would stop them within a fraction of a
# nanometre. vdw's cutoff is raised to 200 nm here so that the force shift
# changes the barrier by less than 1e-4 (docs/model.md); h0 lies beyond it.
scenario: two_particles
seed: 7
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: free, h0: 250e-9, Pe: 10 }
interactions:
  vdw:    { A_H: 1.3e-20, h_cut: 200e-9 }
  edl:    { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted: {}
  normal_dissipation: { alpha_f: 0.34 }
integrator: { kind: verlet, dt: 1e-11 }
run:      { t_end: 1.0e-6, sample_dt: 1e-8 }
