status: ok
error: ""
stop: "plateau"
wall_time: 249.790184316
results:
  N: 3979
  t_reached: 5.288e-05
  k11: 2.2287793276961437e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 3.343168991544216e-11
  t_c: 1.1412257263157023e-05
  t_c11: 0.0005872969713283304
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.045"
  - "domain.G=6.4e5"
  - "seed=1"
