status: ok
error: ""
stop: "plateau"
wall_time: 521.420083126
results:
  N: 4277
  t_reached: 0.00036572
  k11: 2.583975603393784e-20
  k11_smoluchowski: 2.666666666666666e-16
  beta: 3.8759634050906763e-13
  t_c: 0.00012856656547068174
  t_c11: 0.04712714298575233
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=2.0e5"
  - "seed=1"
