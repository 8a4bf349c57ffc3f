sweep: paper
scenario: shear.yaml
set:
  run.trajectory_every: 250      # a frame every 1e-5 s: ~25 MB a run
seeds: 3
points:
  # Figures 5-8: phi x G at psi0 = -40 mV.
  - grid:
      domain.phi: [0.19, 0.25, 0.31, 0.37, 0.43, 0.49]
      domain.G: [6.4e4, 1.0e5, 2.0e5, 4.0e5, 6.4e5, 9.0e5]
  # Figure 9: psi0 x G at phi = 0.40.
  - grid:
      interactions.edl.psi0: [-0.050, -0.045, -0.040, -0.035, -0.030]
      domain.G: [6.4e4, 2.0e5, 6.4e5]
