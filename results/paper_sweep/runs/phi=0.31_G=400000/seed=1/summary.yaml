# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3027..3081 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 3081 of N = 3084 (at least 0.5 N needed)"}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00014139999999999999, unit: s, note: simulated time reached}
strain_reached: {value: 56.559999999999995, unit: "-", note: G t_reached}
samples: {value: 3536, unit: "-"}
steps: {value: 457173, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 457174, unit: "-"}
wall_time: {value: 250.794496264, unit: s}
output_time: {value: 3.5284209200000007, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.6380822588369178e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1822.8988546812236, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 5197, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3081, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 32, unit: "-", note: final}
largest_aggregate: {value: 598, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 761249.70416775474, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.768e-05, unit: s}
smooth_window: {value: 3.5349999999999999e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 8.3373333291425378e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.2505999993713809e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 5.1504693239509078e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0020256165507293164, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -4.9087218456904225, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 7287279.2202076595, unit: s^-1}
growth_a: {value: -2258.4232847338708, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 51040856.246844858, unit: s^-1}
