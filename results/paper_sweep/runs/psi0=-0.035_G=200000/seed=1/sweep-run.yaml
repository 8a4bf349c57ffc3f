status: ok
error: ""
stop: "plateau"
wall_time: 658.799970104
results:
  N: 3979
  t_reached: 0.00018316
  k11: 4.923030535713148e-19
  k11_smoluchowski: 2.666666666666666e-16
  beta: 7.384545803569724e-12
  t_c: 5.6740204249811294e-05
  t_c11: 0.002658840605232043
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.035"
  - "domain.G=2.0e5"
  - "seed=1"
