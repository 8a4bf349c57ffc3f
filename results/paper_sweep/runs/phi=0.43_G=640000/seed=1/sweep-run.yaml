status: ok
error: ""
stop: "plateau"
wall_time: 164.496572093
results:
  N: 4277
  t_reached: 3.296e-05
  k11: 1.5612273094374956e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 2.341840964156244e-10
  t_c: 1.7895053523930827e-06
  t_c11: 7.7999780683256e-05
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
  - "seed=1"
