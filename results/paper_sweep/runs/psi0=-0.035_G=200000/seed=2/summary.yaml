# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3900..3979 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3979 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00018964000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 37.928000000000004, unit: "-", note: G t_reached}
samples: {value: 4742, unit: "-"}
steps: {value: 628793, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 628794, unit: "-"}
wall_time: {value: 612.43545021499995, unit: s}
output_time: {value: 8.2632063199999788, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.0964895963064436e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1026.7090185247403, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7005, unit: "-", note: final}
h_bond: {value: 2.5514096413803646e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3979, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 5, unit: "-", note: final}
largest_aggregate: {value: 3745, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 670460.12782265898, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.372e-05, unit: s}
smooth_window: {value: 4.7410000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.4111704978527075e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 6.6167557467790638e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 5.5593652579166162e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0029673651235025207, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -10.867686897010598, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 6399981.5288867652, unit: s^-1}
growth_a: {value: -2813.7308804210593, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 56816945.759339713, unit: s^-1}
