# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4777..4874 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 4874 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 5.3999999999999998e-05, unit: s, note: simulated time reached}
strain_reached: {value: 21.599999999999998, unit: "-", note: G t_reached}
samples: {value: 1351, unit: "-"}
steps: {value: 207370, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 207371, unit: "-"}
wall_time: {value: 289.87289505299998, unit: s}
output_time: {value: 2.8513975540000067, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.8628854550242344e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 715.38251260810273, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8515, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4874, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 4, unit: "-", note: final}
largest_aggregate: {value: 4726, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 7288330.3613164593, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 3.5600000000000002e-06, unit: s}
smooth_window: {value: 7.1054273576009341e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.1958454375826752e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.7937681563740141e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 8.4451221592007844e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00033437013406179011, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -48.919482809285924, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 84239668.701907903, unit: s^-1}
growth_a: {value: -1713.9768766012862, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 281401694.59136826, unit: s^-1}
