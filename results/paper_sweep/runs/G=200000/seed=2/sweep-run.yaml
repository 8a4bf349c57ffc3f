status: ok
error: ""
stop: "plateau"
wall_time: 1447.38869959
results:
  N: 3979
  t_reached: 0.00055176
  k11: 2.591712506565007e-20
  k11_smoluchowski: 2.666666666666666e-16
  beta: 3.887568759847511e-13
  t_c: 0.00026070756689187025
  t_c11: 0.05050542240311968
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=2.0e5"
  - "seed=2"
