# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3901..3978 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3978 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.2880000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 14.6432, unit: "-", note: G t_reached}
samples: {value: 573, unit: "-"}
steps: {value: 91358, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 91359, unit: "-"}
wall_time: {value: 47.766795408, unit: s}
output_time: {value: 0.43257007100000039, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.7899382415275131e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1912.5838193595739, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6617, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3978, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 24, unit: "-", note: final}
largest_aggregate: {value: 2693, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 427500000.00000006, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.8000000000000002e-07, unit: s}
smooth_window: {value: 1.5999999999999847e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8126585155125478e-16, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.2189877732688221e-09, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -7.846e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -7.8463901542587233e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 4.6538011695906426e-06, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -14.25, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 557142857.14285707, unit: s^-1}
growth_a: {value: 300.36079109062973, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 958105318.74039936, unit: s^-1}
