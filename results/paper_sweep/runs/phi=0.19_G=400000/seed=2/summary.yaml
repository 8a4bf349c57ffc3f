# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 1887..1888 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 1888 of N = 1890 (at least 0.5 N needed)"}
N: {value: 1890, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00040452000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 161.80799999999999, unit: "-", note: G t_reached}
samples: {value: 10114, unit: "-"}
steps: {value: 1236490, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1236491, unit: "-"}
wall_time: {value: 248.61947241199999, unit: s}
output_time: {value: 9.7892138030000115, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.6270648315496757e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 4973.4237950233819, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3288, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1888, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 34, unit: "-", note: final}
largest_aggregate: {value: 186, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 60712.654209815264, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.6480000000000001e-05, unit: s}
smooth_window: {value: 0.00010113, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.7704529026405816e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.6556793539608731e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00015329039274483518, unit: s, note: two-line construction}
t_c11: {value: 0.015565124145852684, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -5.1759918150943518, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 673662.29927042115, unit: s^-1}
growth_a: {value: -1604.6092712919228, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 11107670.920666678, unit: s^-1}
