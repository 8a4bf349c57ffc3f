sweep: small
scenario: shear.yaml
set:
  domain.L: 2.4e-6
  run.sample_dt: 1e-7
seeds: 2
points:
  # Figures 5-8: phi x G at psi0 = -40 mV.
  - grid: { domain.phi: [0.25], domain.G: [4.0e5] }
    set: { run.t_end: 2.5e-4 }
  - grid: { domain.phi: [0.40, 0.49], domain.G: [4.0e5] }
    set: { run.t_end: 1.0e-4 }
  - grid: { domain.phi: [0.25], domain.G: [5.0e5] }
    set: { run.t_end: 1.5e-4 }
  - grid: { domain.phi: [0.40, 0.49], domain.G: [5.0e5] }
    set: { run.t_end: 1.0e-4 }
  - grid: { domain.phi: [0.25], domain.G: [6.5e5] }
    set: { run.t_end: 1.0e-4 }
  - grid: { domain.phi: [0.40, 0.49], domain.G: [6.5e5] }
    set: { run.t_end: 5.0e-5 }
  - grid: { domain.phi: [0.25, 0.40, 0.49], domain.G: [9.0e5] }
    set: { run.t_end: 3.0e-5 }
  # Figure 9: psi0 x G at phi = 0.40 (psi0 = -40 mV is in the blocks above).
  - grid:
      interactions.edl.psi0: [-0.030, -0.035, -0.0375, -0.0425, -0.045, -0.050]
      domain.G: [4.0e5, 5.0e5]
    set: { run.t_end: 1.0e-4 }
