status: ok
error: ""
stop: "plateau"
wall_time: 49.385794833
results:
  N: 2487
  t_reached: 4.196e-05
  k11: 7.044963431243778e-18
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 1.056744514686567e-10
  t_c: 2.6130991722276384e-06
  t_c11: 0.0002972653179684165
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.25"
  - "domain.G=9.0e5"
  - "seed=1"
