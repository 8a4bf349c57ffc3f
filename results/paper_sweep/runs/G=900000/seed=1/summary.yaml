# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3898..3977 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.2520000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 20.268000000000001, unit: "-", note: G t_reached}
samples: {value: 564, unit: "-"}
steps: {value: 96682, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 96683, unit: "-"}
wall_time: {value: 60.161474255000002, unit: s}
output_time: {value: 0.57388650500000005, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.7432593331318456e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1607.0417355499694, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6458, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 30, unit: "-", note: final}
largest_aggregate: {value: 840, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 59387351.778656125, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.6000000000000004e-07, unit: s}
smooth_window: {value: 9.5367431640624089e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.907282823250909e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 5.8609242348763657e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -2.703e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -2.7028407892526161e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 3.3500399334442603e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -40.415789473684214, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 248815789.47368419, unit: s^-1}
growth_a: {value: 40.945282803166833, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 549836377.14710331, unit: s^-1}
