# The stochastic scheme's accuracy study (docs/accuracy.md, scripts/brownian_accuracy):
# a quiescent suspension (G = 0) at phi = 0.3 with the double-layer
# repulsion of the paper's psi0 = -40 mV (Debye length 5 nm, no van der
# Waals and no contact model, so that nothing aggregates), the fluid terms
# and thermal noise; no wall terms (a particle diffuses about 0.1 um over the
# whole study, against a 2 um high cell, and a hydration wall's 0.3 nm decay
# would make the estimator below one of rare wall encounters). Every conservative force is a gradient:
# the configurational temperature <|F|^2>/<laplacian U> is defined.
scenario: brownian_accuracy
seed: 21
material: { R_p: 50e-9, rho_p: 1050 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 4e-6, phi: 0.3, G: 0, min_gap: 5e-9 }
interactions:
  edl:            { psi0: -0.040, kappa_inv: 5e-9, h_cut: 30e-9 }
  stokes_drag:    {}
  fluid_torque:   {}
  brownian:       {}
integrator: { kind: verlet, dt: 5e-10, drag: exact, max_dt_omega: 2.0 }
numerics: { pair_table: 0 }   # the analytic pair force, which the configurational temperature differentiates
run:      { t_end: 1e-7, sample_dt: 1e-9 }
