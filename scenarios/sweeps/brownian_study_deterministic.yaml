# The low-shear study of docs/results.md ("Brownian motion and seeds"), without
# the noise: scenarios/paper_fig3.yaml with the integrator of the Brownian runs
# (verlet, drag: exact, dt = 2e-10 s), in the same cell (3.43 um x 1.71 um,
# N = 300), the same G, runs of 40 strain units (the Brownian sweeps were then
# continued to 80), the same sampling (0.01 strain)
# and stop rule as brownian_study.yaml, three seeds per G. paper_fig3.yaml gives
# its run in seconds, so each G is a block of its own; G = 6.4e4 s^-1 comes last
# (the costliest, and the one the 4000-particle run of docs/results.md answers).
#   mpirun -np 2 --bind-to none ./build/coagulum sweep scenarios/sweeps/brownian_study_deterministic.yaml
sweep: brownian_study_deterministic
scenario: ../paper_fig3.yaml
set:
  domain.L: 3.43e-6
  integrator.drag: exact
  integrator.dt: 2e-10
  integrator.max_dt_omega: 1.5
  run.trajectory_every: 100
  run.stop: { plateau_strain: 10, plateau_tolerance: 0.02, min_rise: 0.5 }
seeds: 3
points:
  - grid: { domain.G: [1.6e5] }
    set: { run.t_end: 2.5e-4, run.sample_dt: 6.25e-8 }
  - grid: { domain.G: [4.0e5] }
    set: { run.t_end: 1.0e-4, run.sample_dt: 2.5e-8 }
  - grid: { domain.G: [9.0e5] }
    set: { run.t_end: 4.4444444444444447e-5, run.sample_dt: 1.1111111111111112e-8 }
  - grid: { domain.G: [6.4e4] }
    set: { run.t_end: 6.25e-4, run.sample_dt: 1.5625e-7 }
