status: ok
error: ""
stop: "plateau"
wall_time: 56.496039836
results:
  N: 1890
  t_reached: 6.624e-05
  k11: 5.5242226059241964e-18
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 8.286333908886297e-11
  t_c: 6.634296127491959e-06
  t_c11: 0.000498845198497854
  Pe: 257.57609425233903
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.19"
  - "domain.G=9.0e5"
  - "seed=2"
