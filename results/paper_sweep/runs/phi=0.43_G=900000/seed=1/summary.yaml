# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4192..4276 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 4276 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.0320000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 18.288, unit: "-", note: G t_reached}
samples: {value: 509, unit: "-"}
steps: {value: 87798, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 87799, unit: "-"}
wall_time: {value: 105.551329184, unit: s}
output_time: {value: 1.059790392, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.9251297124432811e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 831.80383116680696, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7052, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4276, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 20, unit: "-", note: final}
largest_aggregate: {value: 2034, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 72500000, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 6.4000000000000001e-07, unit: s}
smooth_window: {value: 7.6293945312499274e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.1284618240030406e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 6.1926927360045616e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -4.793e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -4.7929381464935771e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 2.9496551724137934e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -39.411764705882355, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 321580882.35294116, unit: s^-1}
growth_a: {value: 131.80480249063692, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 678807622.95208299, unit: s^-1}
