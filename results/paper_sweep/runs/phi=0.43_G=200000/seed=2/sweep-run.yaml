status: ok
error: ""
stop: "plateau"
wall_time: 863.181060019
results:
  N: 4277
  t_reached: 0.00050884
  k11: 1.3544482551531824e-20
  k11_smoluchowski: 2.666666666666666e-16
  beta: 2.0316723827297741e-13
  t_c: 0.00027832186900145705
  t_c11: 0.0899077445517195
  Pe: 57.239132056075334
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=2.0e5"
  - "seed=2"
