# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3901..3978 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.2240000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 20.016000000000002, unit: "-", note: G t_reached}
samples: {value: 557, unit: "-"}
steps: {value: 90307, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 90308, unit: "-"}
wall_time: {value: 68.071250785000004, unit: s}
output_time: {value: 0.61023928299999997, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.267164881433433e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1326.654042030616, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6585, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 28, unit: "-", note: final}
largest_aggregate: {value: 2196, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 56077075.098814227, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.08e-06, unit: s}
smooth_window: {value: 9.5367431640624089e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.6894891883442446e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 5.5342337825163683e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.0563032876049117e-07, unit: s, note: two-line construction}
t_c11: {value: 3.5477955947136566e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -33.313725490196077, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 278186274.50980389, unit: s^-1}
growth_a: {value: -64.945613018615973, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 577644658.28652036, unit: s^-1}
