status: ok
error: ""
stop: "plateau"
wall_time: 199.142753347
results:
  N: 3979
  t_reached: 0.0001004
  k11: 3.4607916079327576e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 5.191187411899137e-11
  t_c: 6.518396043705005e-06
  t_c11: 0.0003782242611530773
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.030"
  - "domain.G=2.0e5"
  - "seed=2"
