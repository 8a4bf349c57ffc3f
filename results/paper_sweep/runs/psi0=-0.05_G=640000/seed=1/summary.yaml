# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3896..3975 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3975 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 8.1719999999999997e-05, unit: s, note: simulated time reached}
strain_reached: {value: 52.300799999999995, unit: "-", note: G t_reached}
samples: {value: 2044, unit: "-"}
steps: {value: 290812, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 290813, unit: "-"}
wall_time: {value: 248.49940712700001, unit: s}
output_time: {value: 3.1804364860000054, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.2885390329416581e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1170.2724097501584, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6698, unit: "-", note: final}
h_bond: {value: 2.3796388925377119e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3975, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 24, unit: "-", note: final}
largest_aggregate: {value: 1151, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 1316295.4887101434, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 6.9600000000000003e-06, unit: s}
smooth_window: {value: 1.3877787807814325e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 8.6603268193013682e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.2990490228952054e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 3.0048426718636891e-05, unit: s, note: two-line construction}
t_c11: {value: 0.001511438743856472, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -8.2964178369056416, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 10438601.34288729, unit: s^-1}
growth_a: {value: -3309.8440413467642, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 120312827.18587109, unit: s^-1}
