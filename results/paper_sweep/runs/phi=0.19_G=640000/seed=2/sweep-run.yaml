status: ok
error: ""
stop: "plateau"
wall_time: 107.360336954
results:
  N: 1890
  t_reached: 0.00012104
  k11: 2.704460339779831e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 4.056690509669747e-11
  t_c: 2.610489547909092e-05
  t_c11: 0.0010189581565921324
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.19"
  - "domain.G=6.4e5"
  - "seed=2"
