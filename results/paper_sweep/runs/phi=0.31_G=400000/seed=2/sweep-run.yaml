status: ok
error: ""
stop: "plateau"
wall_time: 395.318489152
results:
  N: 3084
  t_reached: 0.00014496
  k11: 9.395147201543839e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.4092720802315762e-11
  t_c: 5.037519525676532e-05
  t_c11: 0.0017975493111681263
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=4.0e5"
  - "seed=2"
