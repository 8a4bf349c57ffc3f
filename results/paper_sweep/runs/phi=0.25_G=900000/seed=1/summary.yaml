# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2428..2477 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 2477 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 4.1959999999999998e-05, unit: s, note: simulated time reached}
strain_reached: {value: 37.763999999999996, unit: "-", note: G t_reached}
samples: {value: 1050, unit: "-"}
steps: {value: 158030, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 158031, unit: "-"}
wall_time: {value: 49.385794832999999, unit: s}
output_time: {value: 0.72754933999999982, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 8.4963702906654402e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3199.9080005573392, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4069, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2477, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 68, unit: "-", note: final}
largest_aggregate: {value: 224, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 4183131.7844220148, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 3.5600000000000002e-06, unit: s}
smooth_window: {value: 7.1054273576009341e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 7.0449634312437779e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.056744514686567e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.6130991722276384e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00029726531796841652, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -21.846960167714887, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 60556765.03789711, unit: s^-1}
growth_a: {value: -170.14209758444491, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 117307438.33527145, unit: s^-1}
