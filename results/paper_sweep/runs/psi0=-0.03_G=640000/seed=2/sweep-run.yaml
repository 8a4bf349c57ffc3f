status: t_c_not_reached
error: "the two lines intersect at t = -1.198e-06 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 52.369569214
results:
  N: 3979
  t_reached: 2.3520000000000002e-05
  k11: 2.5494857889148816e-16
  k11_smoluchowski: 8.533333333333331e-16
  beta: 3.824228683372323e-09
  t_c: ~
  t_c11: 5.134193548387098e-06
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.030"
  - "domain.G=6.4e5"
  - "seed=2"
