status: ok
error: ""
stop: "plateau"
wall_time: 147.271696685
results:
  N: 3680
  t_reached: 9.916e-05
  k11: 9.272201293259017e-19
  k11_smoluchowski: 5.333333333333332e-16
  beta: 1.3908301939888529e-11
  t_c: 2.6019732165836452e-05
  t_c11: 0.0015263991001181515
  Pe: 114.47826411215067
sets:
  - "integrator.dt=1e-9"
  - "integrator.drag=gjf"
  - "integrator.refine=3"
  - "integrator.max_dt_omega=1.5"
  - "run.trajectory_every=2500"
  - "run.stop={plateau_strain: 10}"
  - "domain.phi=0.37"
  - "domain.G=4.0e5"
  - "seed=1"
