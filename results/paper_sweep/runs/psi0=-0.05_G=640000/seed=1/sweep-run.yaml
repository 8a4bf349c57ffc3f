status: ok
error: ""
stop: "plateau"
wall_time: 248.499407127
results:
  N: 3979
  t_reached: 8.172e-05
  k11: 8.660326819301368e-19
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.2990490228952054e-11
  t_c: 3.004842671863689e-05
  t_c11: 0.001511438743856472
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.050"
  - "domain.G=6.4e5"
  - "seed=1"
