status: t_c_not_reached
error: "growth line not fitted: 0 sample(s) with 0.2 <= n_p/max <= 0.8"
stop: "t_end"
wall_time: 373.229029376
results:
  N: 3979
  t_reached: 0.001
  k11: 3.5246347312187365e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 5.2869520968281064e-11
  t_c: ~
  t_c11: 0.00037137333333333276
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.050"
  - "domain.G=2.0e5"
  - "seed=1"
