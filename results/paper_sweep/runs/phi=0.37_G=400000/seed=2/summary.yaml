# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3603..3675 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 3675 of N = 3680 (at least 0.5 N needed)"}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 9.7480000000000009e-05, unit: s, note: simulated time reached}
strain_reached: {value: 38.992000000000004, unit: "-", note: G t_reached}
samples: {value: 2438, unit: "-"}
steps: {value: 338029, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 338030, unit: "-"}
wall_time: {value: 452.07357762999999, unit: s}
output_time: {value: 3.7351958079999985, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.1562861627755339e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 747.73005264346625, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6319, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3675, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 15, unit: "-", note: final}
largest_aggregate: {value: 1922, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 1456849.2670341767, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.22e-05, unit: s}
smooth_window: {value: 2.4370000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.1205925979348321e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.6808888969022486e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.6949924590201976e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0012629995714970798, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -23.552949826822235, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 15240701.369942531, unit: s^-1}
growth_a: {value: -2135.5143569481097, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 93606835.570151776, unit: s^-1}
