status: t_c_not_reached
error: "the two lines intersect at t = -5.898e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 53.146350315
results:
  N: 2487
  t_reached: 4.392e-05
  k11: 1.0280371441308456e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 1.5420557161962687e-10
  t_c: ~
  t_c11: 0.00020371085873897195
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.25"
  - "domain.G=9.0e5"
  - "seed=2"
