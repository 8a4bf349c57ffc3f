# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3898..3977 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 8.3880000000000003e-05, unit: s, note: simulated time reached}
strain_reached: {value: 33.552, unit: "-", note: G t_reached}
samples: {value: 2098, unit: "-"}
steps: {value: 297221, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 297222, unit: "-"}
wall_time: {value: 163.49068947200001, unit: s}
output_time: {value: 1.8616392069999987, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.130567390161113e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1817.9689678958941, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6894, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 14, unit: "-", note: final}
largest_aggregate: {value: 1936, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 2023590.0178442828, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 8.6799999999999999e-06, unit: s}
smooth_window: {value: 1.7347234759767905e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.3313842562797448e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.9970763844196178e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.0972273386462955e-05, unit: s, note: two-line construction}
t_c11: {value: 0.00098315369341434164, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -22.731711145996861, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 26996674.165304504, unit: s^-1}
growth_a: {value: -2071.970148477174, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 124708467.23461981, unit: s^-1}
