status: ok
error: ""
stop: "plateau"
wall_time: 100.315403972
results:
  N: 3680
  t_reached: 2.508e-05
  k11: 2.885826870516671e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 4.3287403057750073e-10
  t_c: 3.6973571724538905e-07
  t_c11: 4.904341232227488e-05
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
  - "seed=2"
