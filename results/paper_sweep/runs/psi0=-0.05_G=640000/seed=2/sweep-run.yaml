status: ok
error: ""
stop: "plateau"
wall_time: 249.126235881
results:
  N: 3979
  t_reached: 8.956e-05
  k11: 7.393696566784952e-19
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.1090544850177432e-11
  t_c: 3.711563935521244e-05
  t_c11: 0.0017703666049745926
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.050"
  - "domain.G=6.4e5"
  - "seed=2"
