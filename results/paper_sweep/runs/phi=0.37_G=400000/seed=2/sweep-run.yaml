status: ok
error: ""
stop: "plateau"
wall_time: 452.07357763
results:
  N: 3680
  t_reached: 9.748000000000001e-05
  k11: 1.1205925979348321e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.6808888969022486e-11
  t_c: 2.6949924590201976e-05
  t_c11: 0.0012629995714970798
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.37"
  - "domain.G=4.0e5"
  - "seed=2"
