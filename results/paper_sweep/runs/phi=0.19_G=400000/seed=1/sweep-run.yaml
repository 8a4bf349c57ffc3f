status: ok
error: ""
stop: "plateau"
wall_time: 380.106739026
results:
  N: 1890
  t_reached: 0.00044336
  k11: 2.8461375878678896e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 4.269206381801834e-12
  t_c: 0.000186981472517822
  t_c11: 0.009682356658178896
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.19"
  - "domain.G=4.0e5"
  - "seed=1"
