status: ok
error: ""
stop: "plateau"
wall_time: 100.921204219
results:
  N: 2487
  t_reached: 7.936e-05
  k11: 5.263236625202107e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 7.894854937803163e-11
  t_c: 1.5187205466774097e-05
  t_c11: 0.0003978964738991059
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.25"
  - "domain.G=6.4e5"
  - "seed=2"
