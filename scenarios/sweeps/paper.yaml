# The paper-size parametric study (its Figures 5-9): the paper's scene
# (scenarios/paper_fig3.yaml: 12.5 um x 6.25 um, N = 3979 at phi = 0.40, all nine
# force plug-ins) over phi = 0.19 ... 0.49 and G = 6.4e4 ... 9e5 s^-1 at
# psi0 = -40 mV, and psi0 = -50 ... -30 mV at phi = 0.40 for three shear rates;
# three seeds per point, each run to 1 ms (1e7 steps of 1e-10 s). 51 points,
# 153 runs, about 5e12 particle-steps: of the order of 500 core-hours on this
# machine's cores (docs/sweeps.md, "Cost"), i.e. a cluster job:
#   mpirun -np 64 --bind-to none ./build/coagulum sweep scenarios/sweeps/paper.yaml
# (one thread per rank there; a killed job continues where it stopped when
# launched again). At the low shear rates this model may not coagulate within
# 1 ms (docs/results.md); those runs end as t_c_not_reached.
sweep: paper
scenario: ../paper_fig3.yaml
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
