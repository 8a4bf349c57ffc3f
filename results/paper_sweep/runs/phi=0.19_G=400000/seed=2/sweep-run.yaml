status: ok
error: ""
stop: "plateau"
wall_time: 248.619472412
results:
  N: 1890
  t_reached: 0.00040452
  k11: 1.7704529026405816e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 2.655679353960873e-12
  t_c: 0.00015329039274483518
  t_c11: 0.015565124145852684
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.19"
  - "domain.G=4.0e5"
  - "seed=2"
