status: ok
error: ""
stop: "plateau"
wall_time: 56.257765907
results:
  N: 3084
  t_reached: 3.08e-05
  k11: 1.2549281268567295e-17
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 1.8823921902850946e-10
  t_c: 8.536957584311147e-07
  t_c11: 0.00013457535948898484
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=9.0e5"
  - "seed=2"
