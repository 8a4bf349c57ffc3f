# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3979..3979 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3979 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00067011999999999996, unit: s, note: simulated time reached}
strain_reached: {value: 134.024, unit: "-", note: G t_reached}
samples: {value: 16754, unit: "-"}
steps: {value: 1924484, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1924485, unit: "-"}
wall_time: {value: 1571.574921957, unit: s}
output_time: {value: 42.097601217999937, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.2640028842247917e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1224.5575906769629, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7222, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3979, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 9, unit: "-", note: final}
largest_aggregate: {value: 3206, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 193912.06871119735, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.0880000000000001e-05, unit: s}
smooth_window: {value: 2.1684043449706199e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.2758091960729905e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.9137137941094862e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00036194686494025433, unit: s, note: two-line construction}
t_c11: {value: 0.010259804937479465, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -4.8534482925118416, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 162373.90261958359, unit: s^-1}
growth_a: {value: -7103.9496701784346, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 19776015.874785177, unit: s^-1}
