status: ok
error: ""
stop: "plateau"
wall_time: 994.00047945
results:
  N: 4874
  t_reached: 0.00031388
  k11: 7.208501255747096e-20
  k11_smoluchowski: 2.666666666666666e-16
  beta: 1.0812751883620646e-12
  t_c: 0.00017721605897665665
  t_c11: 0.01482409767985161
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=2.0e5"
  - "seed=2"
