status: t_c_not_reached
error: "the two lines intersect at t = -1.753e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 164.389748881
results:
  N: 3680
  t_reached: 2.568e-05
  k11: 2.8115156888588164e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 4.2172735332882256e-10
  t_c: ~
  t_c11: 5.033967893627372e-05
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.37"
  - "domain.G=9.0e5"
  - "seed=1"
