# The small parametric study behind docs/results.md's Figures 5-9: the quick
# start's physics (all nine force plug-ins, MODEL.md §1) in a 2.4 um x 1.2 um
# cell (N = 92 / 147 / 180 at phi = 0.25 / 0.40 / 0.49), two seeds per point,
# 24 points, 48 runs, 6.6e9 particle-steps. Measured on this shared 2-core
# machine: 15.6 minutes in all as
#   mpirun -np 2 --bind-to none ./build/coagulum sweep scenarios/sweeps/small.yaml
# and 17.2 minutes serially (docs/sweeps.md, "Cost"). The shear rates are where this model
# coagulates within a run (docs/results.md): at psi0 = -40 mV an isolated pair
# needs G of a few 1e5 s^-1 to be pushed over the double-layer barrier. Each
# block ends its runs (run.t_end) once n_p has levelled off at its slowest point.
sweep: small
scenario: ../quickstart.yaml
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
