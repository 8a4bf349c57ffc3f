status: ok
error: ""
stop: "plateau"
wall_time: 178.422463863
results:
  N: 4277
  t_reached: 7.092e-05
  k11: 3.2312898534762384e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 4.846934780214359e-11
  t_c: 1.3958413468993663e-05
  t_c11: 0.0003768630895239185
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=4.0e5"
  - "seed=2"
