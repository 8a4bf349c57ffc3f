status: ok
error: ""
stop: "plateau"
wall_time: 199.35499594
results:
  N: 2487
  t_reached: 0.00022304
  k11: 4.829470556904935e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 7.244205835357405e-12
  t_c: 9.258903281409651e-05
  t_c11: 0.0043363413645214855
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.25"
  - "domain.G=4.0e5"
  - "seed=1"
