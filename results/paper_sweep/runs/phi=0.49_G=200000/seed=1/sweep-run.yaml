status: ok
error: ""
stop: "plateau"
wall_time: 940.814400683
results:
  N: 4874
  t_reached: 0.00026936
  k11: 8.29173717464042e-20
  k11_smoluchowski: 2.666666666666666e-16
  beta: 1.243760576196063e-12
  t_c: 0.0001392268857320956
  t_c11: 0.012887471526153627
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.49"
  - "domain.G=2.0e5"
  - "seed=1"
