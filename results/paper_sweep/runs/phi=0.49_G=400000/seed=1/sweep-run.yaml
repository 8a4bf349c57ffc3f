status: ok
error: ""
stop: "plateau"
wall_time: 331.854859077
results:
  N: 4874
  t_reached: 5.4800000000000004e-05
  k11: 2.7971772770457086e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 4.195765915568564e-11
  t_c: 7.88921509460086e-06
  t_c11: 0.00038202629349752776
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=4.0e5"
  - "seed=1"
