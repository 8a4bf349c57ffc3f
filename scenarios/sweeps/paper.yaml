# The paper-size parametric study (its Figures 5-9): the paper's scene
# (scenarios/paper_fig3.yaml: 12.5 um x 6.25 um, N = 3979 at phi = 0.40, all nine
# force plug-ins) over G = 6.4e4 ... 9e5 s^-1 at phi = 0.40 and at phi = 0.19 ...
# 0.49 (psi0 = -40 mV), and psi0 = -50 ... -30 mV at phi = 0.40 for three shear
# rates; two seeds per point, each run to 1 ms or until n_p has levelled off.
# 54 points, 108 runs. The step is the long one of docs/accuracy.md (drag: gjf,
# dt = 1e-9 s, refine 3, max_dt_omega 1.5: the quick start's t_c and k11
# within their paired scatter of explicit Verlet at 1e-10 s); a dispersed run
# takes about 3-4 min of one core, a coagulating one longer per simulated time
# but stops on its plateau. One rank per core, one thread per rank:
#   OMP_NUM_THREADS=1 ./build/coagulum sweep scenarios/sweeps/paper.yaml --out results/paper_sweep
#   OMP_NUM_THREADS=1 mpirun -np 2 --bind-to none ./build/coagulum sweep ...   (both cores)
# A killed sweep continues where it stopped when launched again (finished runs
# are kept by their record and summary; results/paper_sweep/ holds those of
# the runs made so far, docs/results.md what they show).
sweep: paper
scenario: ../paper_fig3.yaml
set:
  integrator.dt: 1e-9
  integrator.drag: gjf
  integrator.refine: 3
  integrator.max_dt_omega: 1.5
  run.trajectory_every: 2500     # a frame every 1e-4 s
  run.stop: { plateau_strain: 10 }
seeds: 2
points:
  # The shear rates at the paper's phi = 0.40 (Figures 5-7; with the block
  # below, Figure 8; its psi0 = -40 mV row is Figure 9's).
  - grid:
      domain.G: [6.4e4, 1.0e5, 2.0e5, 4.0e5, 6.4e5, 9.0e5]
  # Figures 5-8: phi x G at psi0 = -40 mV.
  - grid:
      domain.phi: [0.19, 0.25, 0.31, 0.37, 0.43, 0.49]
      domain.G: [6.4e4, 1.0e5, 2.0e5, 4.0e5, 6.4e5, 9.0e5]
  # Figure 9: psi0 x G at phi = 0.40 (psi0 = -40 mV is the first block's).
  - grid:
      interactions.edl.psi0: [-0.050, -0.045, -0.035, -0.030]
      domain.G: [6.4e4, 2.0e5, 6.4e5]
