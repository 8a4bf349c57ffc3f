status: ok
error: ""
stop: "plateau"
wall_time: 84.938554961
results:
  N: 3979
  t_reached: 3.716e-05
  k11: 1.2574227561622528e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 1.8861341342433795e-10
  t_c: 1.764022526715401e-06
  t_c11: 0.00010409827104689644
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.G=6.4e5"
  - "seed=1"
