status: ok
error: ""
stop: "plateau"
wall_time: 943.506572249
results:
  N: 3979
  t_reached: 0.00080216
  k11: 2.842776589366772e-20
  k11_smoluchowski: 8.533333333333331e-17
  beta: 4.2641648840501587e-13
  t_c: 0.00041199173562858626
  t_c11: 0.04604496019177882
  Pe: 18.316522257944108
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "interactions.edl.psi0=-0.030"
  - "domain.G=6.4e4"
  - "seed=2"
