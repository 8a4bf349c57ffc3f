status: ok
error: ""
stop: "plateau"
wall_time: 204.055448494
results:
  N: 3979
  t_reached: 0.00010424
  k11: 6.550575904088597e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 9.825863856132898e-11
  t_c: 5.8719771716782e-06
  t_c11: 0.00019982294199478586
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
  - "seed=1"
