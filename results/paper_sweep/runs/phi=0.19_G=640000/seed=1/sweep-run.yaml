status: ok
error: ""
stop: "plateau"
wall_time: 119.20361199
results:
  N: 1890
  t_reached: 0.00013268
  k11: 2.6107106468890196e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 3.9160659703335296e-11
  t_c: 2.8252500348420915e-05
  t_c11: 0.0010555485824070084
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
  - "seed=1"
