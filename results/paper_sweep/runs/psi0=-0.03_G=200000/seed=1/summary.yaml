# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3900..3979 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3979 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00010424, unit: s, note: simulated time reached}
strain_reached: {value: 20.848000000000003, unit: "-", note: G t_reached}
samples: {value: 2607, unit: "-"}
steps: {value: 386874, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 386875, unit: "-"}
wall_time: {value: 204.05544849399999, unit: s}
output_time: {value: 1.9895836209999993, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.1084154218535884e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1895.9258517979517, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6901, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3979, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 5, unit: "-", note: final}
largest_aggregate: {value: 3742, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 9956314.225680422, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 4.16e-06, unit: s}
smooth_window: {value: 5.6843418860807473e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 6.5505759040885969e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 9.8258638561328984e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 5.8719771716782e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00019982294199478586, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -43.390078151546042, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 46045900.140044011, unit: s^-1}
growth_a: {value: -474.6820962064287, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 119495098.84181964, unit: s^-1}
