# Bench scene (B): normal forces only: DLVO (vdw + edl) joined to the shifted
# JKR branch, plus Stokes drag; quiescent (G = 0), 4000 particles (N = 3979) at
# phi = 0.40, velocity Verlet at dt = 1e-10 s. No contact sub-models, no wall
# term, no fluid torque.
scenario: bench_B_normal
seed: 1
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: shear_cell_2d, L: 12.5e-6, phi: 0.40, G: 0, min_gap: 1e-9 }
interactions:
  vdw:         { A_H: 1.3e-20, h_cut: 30e-9 }
  edl:         { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted: {}
  stokes_drag: {}
integrator: { kind: verlet, dt: 1e-10 }
run:        { t_end: 1e-6, sample_dt: 4e-8 }
