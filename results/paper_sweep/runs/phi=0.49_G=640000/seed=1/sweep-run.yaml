status: t_c_not_reached
error: "the two lines intersect at t = -1.385e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 174.319902054
results:
  N: 4874
  t_reached: 2.684e-05
  k11: 2.137899027744229e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 3.2068485416163445e-10
  t_c: ~
  t_c11: 4.998343015913109e-05
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=6.4e5"
  - "seed=1"
