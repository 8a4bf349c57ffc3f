status: t_c_not_reached
error: "the two lines intersect at t = -4.292e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 58.853587861
results:
  N: 3979
  t_reached: 2.8120000000000002e-05
  k11: 1.9369731785316135e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 2.9054597677974206e-10
  t_c: ~
  t_c11: 6.75773605655931e-05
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
  - "seed=2"
