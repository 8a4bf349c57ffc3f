status: ok
error: ""
stop: "plateau"
wall_time: 74.00213176
results:
  N: 1890
  t_reached: 6.568000000000001e-05
  k11: 5.197316788564203e-18
  k11_smoluchowski: 1.1999999999999998e-15
  beta: 7.795975182846308e-11
  t_c: 1.1157239362346008e-05
  t_c11: 0.0005302220423550283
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
  - "seed=1"
