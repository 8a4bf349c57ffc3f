status: t_c_not_reached
error: "the run ends before n_p levels off (no plateau after the growth window)"
stop: "t_end"
wall_time: 236.183819941
results:
  N: 3084
  t_reached: 0.001
  k11: 5.867231927619678e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 8.800847891429519e-11
  t_c: ~
  t_c11: 0.0002878399999999624
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=2.0e5"
  - "seed=1"
