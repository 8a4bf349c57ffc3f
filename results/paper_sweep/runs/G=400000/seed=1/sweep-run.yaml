status: ok
error: ""
stop: "plateau"
wall_time: 163.490689472
results:
  N: 3979
  t_reached: 8.388e-05
  k11: 1.3313842562797448e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.9970763844196178e-11
  t_c: 2.0972273386462955e-05
  t_c11: 0.0009831536934143416
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=4.0e5"
  - "seed=1"
