status: ok
error: ""
stop: "plateau"
wall_time: 289.872895053
results:
  N: 4874
  t_reached: 5.4e-05
  k11: 3.1958454375826752e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 4.793768156374014e-11
  t_c: 8.445122159200784e-06
  t_c11: 0.0003343701340617901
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
  - "seed=2"
