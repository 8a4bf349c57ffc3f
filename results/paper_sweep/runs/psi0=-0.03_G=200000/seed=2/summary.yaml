# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3898..3977 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.0001004, unit: s, note: simulated time reached}
strain_reached: {value: 20.080000000000002, unit: "-", note: G t_reached}
samples: {value: 2511, unit: "-"}
steps: {value: 371616, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 371617, unit: "-"}
wall_time: {value: 199.142753347, unit: s}
output_time: {value: 1.7057144320000028, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.0416095144098038e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1866.0784475168464, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6901, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 7, unit: "-", note: final}
largest_aggregate: {value: 2944, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 5260106.7788054906, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.5600000000000001e-06, unit: s}
smooth_window: {value: 1.110223024625146e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.4607916079327576e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 5.1911874118991373e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 6.5183960437050053e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00037822426115307727, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -27.495274914089347, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 50320978.024959303, unit: s^-1}
growth_a: {value: -477.17525417860975, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 119307271.01014678, unit: s^-1}
