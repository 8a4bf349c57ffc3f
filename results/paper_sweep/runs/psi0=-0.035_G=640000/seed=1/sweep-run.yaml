status: t_c_not_reached
error: "the two lines intersect at t = -5.58e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 58.978876191
results:
  N: 3979
  t_reached: 2.8120000000000002e-05
  k11: 4.042184850842351e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 6.063277276263528e-10
  t_c: ~
  t_c11: 3.2382372336147966e-05
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.035"
  - "domain.G=6.4e5"
  - "seed=1"
