status: t_c_not_reached
error: "growth line not fitted: 0 sample(s) with 0.2 <= n_p/max <= 0.8"
stop: "t_end"
wall_time: 1297.026869454
results:
  N: 3680
  t_reached: 0.001
  k11: 4.120655971509588e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 6.180983957264383e-11
  t_c: ~
  t_c11: 0.0003434666666666665
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.37"
  - "domain.G=2.0e5"
  - "seed=1"
