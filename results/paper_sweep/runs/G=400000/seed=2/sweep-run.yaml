status: ok
error: ""
stop: "plateau"
wall_time: 179.91595584
results:
  N: 3979
  t_reached: 8.22e-05
  k11: 1.8468954311704848e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 2.770343146755728e-11
  t_c: 1.9873542545842777e-05
  t_c11: 0.0007087327884533109
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=4.0e5"
  - "seed=2"
