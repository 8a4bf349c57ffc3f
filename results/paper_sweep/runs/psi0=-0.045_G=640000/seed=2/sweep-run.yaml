status: ok
error: ""
stop: "plateau"
wall_time: 216.855399404
results:
  N: 3979
  t_reached: 5.1240000000000004e-05
  k11: 3.2019949200089084e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 4.802992380013363e-11
  t_c: 1.1065613990638864e-05
  t_c11: 0.0004087936994326949
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.045"
  - "domain.G=6.4e5"
  - "seed=2"
