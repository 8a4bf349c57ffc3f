# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4191..4276 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 4276 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.2960000000000003e-05, unit: s, note: simulated time reached}
strain_reached: {value: 21.0944, unit: "-", note: G t_reached}
samples: {value: 825, unit: "-"}
steps: {value: 134444, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 134445, unit: "-"}
wall_time: {value: 164.496572093, unit: s}
output_time: {value: 1.5566513559999993, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.003689169970405e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 817.3057850955737, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7258, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4276, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 12, unit: "-", note: final}
largest_aggregate: {value: 2570, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 27416743.755781684, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.08e-06, unit: s}
smooth_window: {value: 1.862645149230939e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.5612273094374956e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.3418409641562439e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.7895053523930827e-06, unit: s, note: two-line construction}
t_c11: {value: 7.7999780683256007e-05, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -43.95967741935484, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 171330645.16129032, unit: s^-1}
growth_a: {value: -422.58821813779457, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 382913438.25665861, unit: s^-1}
