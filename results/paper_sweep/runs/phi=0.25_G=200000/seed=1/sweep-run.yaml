status: t_c_not_reached
error: "the growth line is not steeper than the lag line"
stop: "t_end"
wall_time: 136.837010472
results:
  N: 2487
  t_reached: 0.001
  k11: 9.022157911703804e-18
  k11_smoluchowski: 2.666666666666666e-16
  beta: 1.353323686755571e-10
  t_c: ~
  t_c11: 0.00023211999999998465
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.25"
  - "domain.G=2.0e5"
  - "seed=1"
