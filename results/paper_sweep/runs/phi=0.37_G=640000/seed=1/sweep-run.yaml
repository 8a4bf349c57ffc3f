status: ok
error: ""
stop: "plateau"
wall_time: 289.226261801
results:
  N: 3680
  t_reached: 4.164e-05
  k11: 1.0660723475901053e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.5991085213851583e-10
  t_c: 3.25158748951746e-06
  t_c11: 0.0001327590922148808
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
  - "seed=1"
