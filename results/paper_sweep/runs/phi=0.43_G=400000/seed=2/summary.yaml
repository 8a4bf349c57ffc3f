# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4190..4274 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 4274 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 7.0920000000000005e-05, unit: s, note: simulated time reached}
strain_reached: {value: 28.368000000000002, unit: "-", note: G t_reached}
samples: {value: 1774, unit: "-"}
steps: {value: 259129, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 259130, unit: "-"}
wall_time: {value: 178.42246386299999, unit: s}
output_time: {value: 1.7099847949999978, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.9748358174481471e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1452.3339404110559, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7352, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4274, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 13, unit: "-", note: final}
largest_aggregate: {value: 3622, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 5674474.5225686925, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.1200000000000001e-06, unit: s}
smooth_window: {value: 8.8817841970011676e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.2312898534762384e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.8469347802143587e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.3958413468993663e-05, unit: s, note: two-line construction}
t_c11: {value: 0.00037686308952391851, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -29.63929146537842, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 34219576.719576716, unit: s^-1}
growth_a: {value: -1672.5653061765497, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 151921063.23598227, unit: s^-1}
