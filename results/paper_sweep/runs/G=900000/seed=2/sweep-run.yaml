status: ok
error: ""
stop: "plateau"
wall_time: 68.071250785
results:
  N: 3979
  t_reached: 2.224e-05
  k11: 3.6894891883442446e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 5.534233782516368e-10
  t_c: 1.0563032876049117e-07
  t_c11: 3.5477955947136566e-05
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=9.0e5"
  - "seed=2"
