status: ok
error: ""
stop: "plateau"
wall_time: 667.545635951
results:
  N: 3680
  t_reached: 4.12e-05
  k11: 1.1067429617124743e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.6601144425687118e-10
  t_c: 3.4467433867842505e-06
  t_c11: 0.0001278804582434003
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.37"
  - "domain.G=6.4e5"
  - "seed=2"
