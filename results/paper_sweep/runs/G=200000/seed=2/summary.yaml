# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3969..3978 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3978 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00055175999999999999, unit: s, note: simulated time reached}
strain_reached: {value: 110.352, unit: "-", note: G t_reached}
samples: {value: 13795, unit: "-"}
steps: {value: 1622814, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1622815, unit: "-"}
wall_time: {value: 1447.38869959, unit: s}
output_time: {value: 31.754127715999925, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.8121065900009886e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1121.2012367235509, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7194, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3978, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 7, unit: "-", note: final}
largest_aggregate: {value: 2699, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 39391.809935186488, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 8.8679999999999998e-05, unit: s}
smooth_window: {value: 0.00013794, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.5917125065650069e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.8875687598475111e-13, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00026070756689187025, unit: s, note: two-line construction}
t_c11: {value: 0.050505422403119678, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -19.938620002236117, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 357658.30074234004, unit: s^-1}
growth_a: {value: -5260.4883344101081, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 20458914.957329586, unit: s^-1}
