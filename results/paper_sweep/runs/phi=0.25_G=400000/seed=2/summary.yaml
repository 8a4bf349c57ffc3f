# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2462..2481 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 2481 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00022784000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 91.13600000000001, unit: "-", note: G t_reached}
samples: {value: 5697, unit: "-"}
steps: {value: 698909, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 698910, unit: "-"}
wall_time: {value: 234.31213827799999, unit: s}
output_time: {value: 5.5969793530000116, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 9.7237813488637496e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2982.8117533150516, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4221, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2481, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 41, unit: "-", note: final}
largest_aggregate: {value: 205, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 286269.38009410433, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 6.4280000000000001e-05, unit: s}
smooth_window: {value: 5.6960000000000004e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.8211660979895388e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 7.2317491469843108e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 9.0493808841758683e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0043438107128021472, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -10.078028665225398, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 2155368.7355446392, unit: s^-1}
growth_a: {value: -2354.3797043528457, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 28061026.876058605, unit: s^-1}
