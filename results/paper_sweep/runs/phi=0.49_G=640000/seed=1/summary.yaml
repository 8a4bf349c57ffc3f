# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4777..4874 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 4874 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.6840000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 17.177600000000002, unit: "-", note: G t_reached}
samples: {value: 672, unit: "-"}
steps: {value: 116684, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 116685, unit: "-"}
wall_time: {value: 174.31990205400001, unit: s}
output_time: {value: 1.4688685960000007, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.5396979738828461e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 669.36705806462749, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8364, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4874, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 8, unit: "-", note: final}
largest_aggregate: {value: 4676, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 48756157.635467976, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 6.4000000000000001e-07, unit: s}
smooth_window: {value: 1.1920928955078011e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.137899027744229e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.2068485416163445e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -1.385e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -1.3851807477140183e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 4.9983430159131092e-05, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -41.484210526315792, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 272105263.15789473, unit: s^-1}
growth_a: {value: 2.9666876475214394, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 593008497.24626279, unit: s^-1}
