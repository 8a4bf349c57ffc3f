# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3900..3979 over the last 0.0001563 s (tolerance 0.02 of max n_p), after rising by 3979 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00080216, unit: s, note: simulated time reached}
strain_reached: {value: 51.338239999999999, unit: "-", note: G t_reached}
samples: {value: 20055, unit: "-"}
steps: {value: 2294773, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 2294774, unit: "-"}
wall_time: {value: 943.50657224899999, unit: s}
output_time: {value: 16.036028082000083, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 8.5019015616173438e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2432.1748968107754, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7050, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3979, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 1, unit: "-", note: final}
largest_aggregate: {value: 3979, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 43207.768922237425, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 0.00012084, unit: s}
smooth_window: {value: 0.00020054, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8427765893667717e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.2641648840501587e-13, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00041199173562858626, unit: s, note: two-line construction}
t_c11: {value: 0.046044960191778818, unit: s, note: eq 25}
Pe: {value: 18.316522257944108, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333311e-17, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.3999999999999996e-10, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -25.373829959941681, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 417250.2355633275, unit: s^-1}
growth_a: {value: -10051.119727370664, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 24752073.073973391, unit: s^-1}
