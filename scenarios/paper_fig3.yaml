# The paper's main run (its Figures 3 and 4): 4000 particles (N = 3979) at
# phi = 0.40 in a 12.5 um x 6.25 um shear cell at G = 6.4e4 s^-1, all nine force
# plug-ins at the parameters of MODEL.md §1. Stepped at 1e-9 s with the drag
# inside the step and finer steps where a pair nears contact (drag: gjf,
# refine: 3; docs/accuracy.md: the same t_c and k11 as explicit Verlet at
# 1e-10 s, which `--set integrator.drag=explicit --set integrator.dt=1e-10
# --set integrator.refine=0` gives back): 1 ms in under 3 min on 2 cores.
scenario: paper_fig3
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
integrator: { kind: verlet, dt: 1e-9, drag: gjf, refine: 3 }
run:        { t_end: 1e-3, sample_dt: 4e-8 }
