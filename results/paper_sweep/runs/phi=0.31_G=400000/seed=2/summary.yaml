# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3018..3079 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 3079 of N = 3084 (at least 0.5 N needed)"}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00014495999999999999, unit: s, note: simulated time reached}
strain_reached: {value: 57.983999999999995, unit: "-", note: G t_reached}
samples: {value: 3625, unit: "-"}
steps: {value: 469680, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 469681, unit: "-"}
wall_time: {value: 395.31848915199998, unit: s}
output_time: {value: 5.871243589999998, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.6669167766717551e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1188.1053198587126, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 5267, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3079, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 2, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 25, unit: "-", note: final}
largest_aggregate: {value: 710, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 857834.60315641691, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.1840000000000001e-05, unit: s}
smooth_window: {value: 3.6239999999999999e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 9.3951472015438386e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.4092720802315762e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 5.0375195256765317e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0017975493111681263, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -18.29183818237362, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 6355414.2007238604, unit: s^-1}
growth_a: {value: -2319.5455168371491, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 52037692.292652845, unit: s^-1}
