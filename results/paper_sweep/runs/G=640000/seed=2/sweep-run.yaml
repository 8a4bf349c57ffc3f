status: ok
error: ""
stop: "plateau"
wall_time: 88.483026344
results:
  N: 3979
  t_reached: 3.728e-05
  k11: 1.1485185171306846e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.7227777756960275e-10
  t_c: 2.169817768461642e-06
  t_c11: 0.00011396902439024391
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=6.4e5"
  - "seed=2"
