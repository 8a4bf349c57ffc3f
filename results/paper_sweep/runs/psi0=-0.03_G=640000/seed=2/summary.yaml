# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3899..3978 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3978 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.3520000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 15.052800000000001, unit: "-", note: G t_reached}
samples: {value: 589, unit: "-"}
steps: {value: 95595, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 95596, unit: "-"}
wall_time: {value: 52.369569214000002, unit: s}
output_time: {value: 0.39561324000000037, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.491157814166701e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1825.3921396482388, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6656, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3978, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 19, unit: "-", note: final}
largest_aggregate: {value: 964, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 387499999.99999994, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 4.4000000000000002e-07, unit: s}
smooth_window: {value: 1.5999999999999847e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.5494857889148816e-16, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.8242286833723232e-09, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -1.198e-06 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -1.1976257640456505e-06, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 5.1341935483870981e-06, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: 3.5833333333333339, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 597619047.61904752, unit: s^-1}
growth_a: {value: 349.25029930561107, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 886245909.4899832, unit: s^-1}
