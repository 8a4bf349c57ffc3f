# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3606..3679 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3679 of N = 3680 (at least 0.5 N needed)"}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.508e-05, unit: s, note: simulated time reached}
strain_reached: {value: 22.571999999999999, unit: "-", note: G t_reached}
samples: {value: 628, unit: "-"}
steps: {value: 101481, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 101482, unit: "-"}
wall_time: {value: 100.315403972, unit: s}
output_time: {value: 1.5154041110000001, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.5001145394380628e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1011.6193125068344, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6025, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3679, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 33, unit: "-", note: final}
largest_aggregate: {value: 735, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 37517780.938833572, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.1600000000000001e-06, unit: s}
smooth_window: {value: 1.4901161193847512e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8858268705166711e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.3287403057750073e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 3.6973571724538905e-07, unit: s, note: two-line construction}
t_c11: {value: 4.9043412322274879e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -33.086956521739133, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 200395256.91699603, unit: s^-1}
growth_a: {value: -115.82950606444899, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 424183616.23256266, unit: s^-1}
