status: ok
error: ""
stop: "plateau"
wall_time: 153.87589098
results:
  N: 4277
  t_reached: 3.264e-05
  k11: 1.4353391830926955e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 2.1530087746390435e-10
  t_c: 1.831570558672044e-06
  t_c11: 8.484084400904295e-05
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=6.4e5"
  - "seed=2"
