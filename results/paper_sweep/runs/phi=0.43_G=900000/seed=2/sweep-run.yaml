status: t_c_not_reached
error: "the two lines intersect at t = -1.024e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 77.618914557
results:
  N: 4277
  t_reached: 2.012e-05
  k11: 3.7887940635285013e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 5.683191095292753e-10
  t_c: ~
  t_c11: 3.214093605800923e-05
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=9.0e5"
  - "seed=2"
