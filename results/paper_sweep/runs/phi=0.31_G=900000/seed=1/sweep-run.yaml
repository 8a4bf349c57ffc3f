status: t_c_not_reached
error: "the two lines intersect at t = -1.439e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 110.494597664
results:
  N: 3084
  t_reached: 3.16e-05
  k11: 1.8307675189178892e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 2.7461512783768344e-10
  t_c: ~
  t_c11: 9.224677740863787e-05
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=9.0e5"
  - "seed=1"
