status: t_c_not_reached
error: "no aggregates formed (n_p = 0 throughout)"
stop: "t_end"
wall_time: 223.670938298
results:
  N: 3979
  t_reached: 0.001
  k11: 0
  k11_smoluchowski: 8.533333333333331e-17
  beta: 0
  t_c: ~
  t_c11: ~
  Pe: 18.316522257944108
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.035"
  - "domain.G=6.4e4"
  - "seed=1"
