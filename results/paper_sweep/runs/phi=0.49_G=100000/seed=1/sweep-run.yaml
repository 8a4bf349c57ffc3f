status: t_c_not_reached
error: "no aggregates formed (n_p = 0 throughout)"
stop: "t_end"
wall_time: 363.40449768
results:
  N: 4874
  t_reached: 0.001
  k11: 0
  k11_smoluchowski: 1.333333333333333e-16
  beta: 0
  t_c: ~
  t_c11: ~
  Pe: 28.619566028037667
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=1.0e5"
  - "seed=1"
