# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2430..2478 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 2478 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 4.392e-05, unit: s, note: simulated time reached}
strain_reached: {value: 39.527999999999999, unit: "-", note: G t_reached}
samples: {value: 1099, unit: "-"}
steps: {value: 168910, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 168911, unit: "-"}
wall_time: {value: 53.146350314999999, unit: s}
output_time: {value: 0.76291620900000101, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 8.2639729237633162e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3178.2050695648036, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4058, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2478, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 64, unit: "-", note: final}
largest_aggregate: {value: 165, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 6104240.1357375737, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.2800000000000002e-06, unit: s}
smooth_window: {value: 4.547473508864598e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.0280371441308456e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.5420557161962687e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -5.898e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -5.8975679780302327e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 0.00020371085873897195, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -17.946753246753246, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 60270562.770562768, unit: s^-1}
growth_a: {value: 9.481388335044926, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 106778109.07435133, unit: s^-1}
