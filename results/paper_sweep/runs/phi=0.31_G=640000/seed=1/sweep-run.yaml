status: ok
error: ""
stop: "plateau"
wall_time: 149.764245606
results:
  N: 3084
  t_reached: 5.508e-05
  k11: 6.3999297966987235e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 9.599894695048086e-11
  t_c: 7.085779116531457e-06
  t_c11: 0.00026388165053263144
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.31"
  - "domain.G=6.4e5"
  - "seed=1"
