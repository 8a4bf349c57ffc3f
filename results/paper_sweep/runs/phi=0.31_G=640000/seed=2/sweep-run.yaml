status: ok
error: ""
stop: "plateau"
wall_time: 144.033265785
results:
  N: 3084
  t_reached: 5.58e-05
  k11: 6.330301897909159e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 9.495452846863741e-11
  t_c: 7.295627078928193e-06
  t_c11: 0.00026678412266619236
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=6.4e5"
  - "seed=2"
