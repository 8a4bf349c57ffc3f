# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3015..3075 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3075 of N = 3084 (at least 0.5 N needed)"}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.1600000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 28.440000000000001, unit: "-", note: G t_reached}
samples: {value: 791, unit: "-"}
steps: {value: 128418, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 128419, unit: "-"}
wall_time: {value: 110.494597664, unit: s}
output_time: {value: 1.1775900279999993, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.8598683255168344e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1162.2106665386736, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 5010, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3075, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 53, unit: "-", note: final}
largest_aggregate: {value: 565, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 16716031.099592743, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.48e-06, unit: s}
smooth_window: {value: 2.9103830456733424e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.8307675189178892e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.7461512783768344e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -1.439e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -1.4389581243772795e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 9.2246777408637869e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -32.613190730837793, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 123922125.66844919, unit: s^-1}
growth_a: {value: -18.727557421790834, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 220419953.32452554, unit: s^-1}
