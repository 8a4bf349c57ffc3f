# The low-shear study of docs/results.md ("Brownian motion and seeds"), with
# Brownian motion and seeds: brownian_study.yaml started from
# scenarios/paper_fig3_brownian_seeded.yaml with 2 doublets and 2 triplets
# bonded at the primary minimum (10 of the N = 300 particles, 3.3 %, about the
# share of the 4000-particle seeded scenarios), the rest placed at random.
#   mpirun -np 2 --bind-to none ./build/coagulum sweep scenarios/sweeps/brownian_study_seeded.yaml
sweep: brownian_study_seeded
scenario: ../paper_fig3_brownian_seeded.yaml
set:
  domain.L: 3.43e-6
  initial.doublets: 2
  initial.triplets: 2
  run.strain_end: 80
  run.sample_strain: 0.01
  run.trajectory_every: 100
  run.stop: { plateau_strain: 10, plateau_tolerance: 0.02, min_rise: 0.5 }
seeds: 3
points:
  - grid: { domain.G: [6.4e4, 1.6e5, 4.0e5, 9.0e5] }
