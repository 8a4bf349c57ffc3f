# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3021..3082 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3082 of N = 3084 (at least 0.5 N needed)"}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.0800000000000003e-05, unit: s, note: simulated time reached}
strain_reached: {value: 27.720000000000002, unit: "-", note: G t_reached}
samples: {value: 771, unit: "-"}
steps: {value: 120540, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 120541, unit: "-"}
wall_time: {value: 56.257765907, unit: s}
output_time: {value: 0.55121216100000059, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.474799701594201e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2142.6375195784576, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4954, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3082, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 63, unit: "-", note: final}
largest_aggregate: {value: 369, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 11458264.022889081, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.2800000000000002e-06, unit: s}
smooth_window: {value: 4.547473508864598e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.2549281268567295e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.8823921902850946e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 8.5369575843111472e-07, unit: s, note: two-line construction}
t_c11: {value: 0.00013457535948898484, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -31.233333333333334, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 125553221.2885154, unit: s^-1}
growth_a: {value: -134.94615672239729, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 247040088.670477, unit: s^-1}
