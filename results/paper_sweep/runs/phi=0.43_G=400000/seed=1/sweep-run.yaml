status: ok
error: ""
stop: "plateau"
wall_time: 165.449240917
results:
  N: 4277
  t_reached: 7.144000000000001e-05
  k11: 1.0198272323590282e-18
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.5297408485385426e-11
  t_c: 1.4528212316655993e-05
  t_c11: 0.0011940786034037158
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.43"
  - "domain.G=4.0e5"
  - "seed=1"
