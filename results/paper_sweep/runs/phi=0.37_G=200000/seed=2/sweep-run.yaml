status: t_c_not_reached
error: "the two lines intersect at t = -0.00135 s, before the run starts: no distinct lag phase"
stop: "t_end"
wall_time: 214.61080102
results:
  N: 3680
  t_reached: 0.001
  k11: 4.120655971509626e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 6.18098395726444e-11
  t_c: ~
  t_c11: 0.0003434666666666634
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
  - "seed=2"
