status: ok
error: ""
stop: "plateau"
wall_time: 1571.574921957
results:
  N: 3979
  t_reached: 0.00067012
  k11: 1.2758091960729905e-19
  k11_smoluchowski: 2.666666666666666e-16
  beta: 1.9137137941094862e-12
  t_c: 0.00036194686494025433
  t_c11: 0.010259804937479465
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=2.0e5"
  - "seed=1"
