# The low-shear study of docs/results.md ("Brownian motion and seeds"), with
# Brownian motion: scenarios/paper_fig3_brownian.yaml (phi = 0.40,
# psi0 = -40 mV, all nine force plug-ins plus brownian, verlet with the drag
# and the noise integrated exactly at dt = 2e-10 s) in the quick start's cell,
# 3.43 um x 1.71 um (N = 300), over the paper's range of G, three seeds per G.
# Each run lasts 80 strain units (1.25 ms at 6.4e4 s^-1, 89 us at 9e5 s^-1),
# and stops once n_p has levelled off (run.stop); the runs of docs/results.md
# were first run to 40 and then continued from their checkpoints by this file
# with 80 (a longer strain_end continues a finished sweep). The lowest G is
# second, so that 1.6e5 s^-1 (the costly point that coagulates) runs first.
# Its companions:
# brownian_study_seeded.yaml (the same with seed aggregates) and
# brownian_study_deterministic.yaml (the same without the noise).
#   mpirun -np 2 --bind-to none ./build/coagulum sweep scenarios/sweeps/brownian_study.yaml
sweep: brownian_study
scenario: ../paper_fig3_brownian.yaml
set:
  domain.L: 3.43e-6
  run.strain_end: 80
  run.sample_strain: 0.01
  run.trajectory_every: 100
  run.stop: { plateau_strain: 10, plateau_tolerance: 0.02, min_rise: 0.5 }
seeds: 3
points:
  - grid: { domain.G: [1.6e5, 6.4e4, 4.0e5, 9.0e5] }
