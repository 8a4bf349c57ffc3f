# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3604..3677 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 3677 of N = 3680 (at least 0.5 N needed)"}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.5680000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 23.112000000000002, unit: "-", note: G t_reached}
samples: {value: 643, unit: "-"}
steps: {value: 104604, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 104605, unit: "-"}
wall_time: {value: 164.389748881, unit: s}
output_time: {value: 2.7568040620000005, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.5621412025265324e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 636.31704964597111, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6089, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3677, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 44, unit: "-", note: final}
largest_aggregate: {value: 1417, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 36551683.262209579, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 7.6000000000000003e-07, unit: s}
smooth_window: {value: 1.4901161193847512e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8115156888588164e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.2172735332882256e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -1.753e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -1.7533589881826239e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 5.0339678936273718e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -33.691699604743086, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 193421795.59570864, unit: s^-1}
growth_a: {value: 4.4220218501026238, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 410797254.42488432, unit: s^-1}
