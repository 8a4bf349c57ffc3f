# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3899..3978 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.8120000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 17.9968, unit: "-", note: G t_reached}
samples: {value: 704, unit: "-"}
steps: {value: 112085, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 112086, unit: "-"}
wall_time: {value: 58.853587861000001, unit: s}
output_time: {value: 0.61507080099999889, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.7779584936119145e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1904.4718270145497, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6642, unit: "-", note: final}
h_bond: {value: 2.5514096413803646e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 29, unit: "-", note: final}
largest_aggregate: {value: 1398, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 29440333.024976872, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.04e-06, unit: s}
smooth_window: {value: 1.862645149230939e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.9369731785316135e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.9054597677974206e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -4.292e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -4.2918024071233687e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 6.7577360565593096e-05, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -32.885714285714286, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 228646616.54135337, unit: s^-1}
growth_a: {value: 78.387613549621506, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 487916073.24012542, unit: s^-1}
