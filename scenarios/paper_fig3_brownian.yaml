# The paper's Figure 3 run (scenarios/paper_fig3.yaml: 3979 particles, phi = 0.40,
# G = 6.4e4 s^-1, psi0 = -40 mV, all nine force plug-ins) with Brownian motion:
# the thermal forces and torques of the Stokes drag and fluid torque
# (fluctuation-dissipation, MODEL.md §9), integrated by the exact
# Ornstein-Uhlenbeck step of velocity Verlet with the drag split off
# (integrator.drag: exact; the adaptive integrators cannot take noise).
# dt = 2e-10 s: docs/accuracy.md ("Thermal noise") measures the kinetic
# temperature within 1 % and D within its 2 % error there; max_dt_omega = 1.5 as in the
# deterministic run of docs/results.md at this step.
scenario: paper_fig3_brownian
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
integrator: { kind: verlet, drag: exact, dt: 2e-10, max_dt_omega: 1.5 }
# The run in strain units (G t): 64 = 1 ms at G = 6.4e4 s^-1, sampled every
# 2.56e-3 (4e-8 s), so that a sweep over G shears every run equally.
run:        { strain_end: 64, sample_strain: 2.56e-3 }
