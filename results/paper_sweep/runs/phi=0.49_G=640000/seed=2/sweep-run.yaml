status: ok
error: ""
stop: "plateau"
wall_time: 168.735923215
results:
  N: 4874
  t_reached: 2.72e-05
  k11: 3.977712613883302e-17
  k11_smoluchowski: 8.533333333333331e-16
  beta: 5.966568920824954e-10
  t_c: 2.2610955239409136e-07
  t_c11: 2.6864566929133852e-05
  Pe: 183.16522257944106
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=6.4e5"
  - "seed=2"
