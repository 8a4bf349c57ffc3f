status: ok
error: ""
stop: "plateau"
wall_time: 84.500705282
results:
  N: 2487
  t_reached: 7.840000000000001e-05
  k11: 7.051532097686833e-18
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.0577298146530252e-10
  t_c: 1.2881161843731378e-05
  t_c11: 0.0002969884083987269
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
  - "seed=1"
