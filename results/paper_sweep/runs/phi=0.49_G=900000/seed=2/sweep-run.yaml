status: t_c_not_reached
error: "the two lines intersect at t = -2.561e-07 s, before the run starts: no distinct lag phase"
stop: "plateau"
wall_time: 114.996754717
results:
  N: 4874
  t_reached: 1.696e-05
  k11: 6.833104739597431e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 1.0249657109396147e-09
  t_c: ~
  t_c11: 1.563850267379679e-05
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=9.0e5"
  - "seed=2"
