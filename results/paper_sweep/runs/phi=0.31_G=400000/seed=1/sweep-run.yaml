status: ok
error: ""
stop: "plateau"
wall_time: 250.794496264
results:
  N: 3084
  t_reached: 0.0001414
  k11: 8.337333329142538e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.2505999993713809e-11
  t_c: 5.150469323950908e-05
  t_c11: 0.0020256165507293164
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
  - "seed=1"
