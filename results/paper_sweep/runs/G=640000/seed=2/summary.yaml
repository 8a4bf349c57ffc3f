# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3899..3978 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3978 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.7280000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 23.859200000000001, unit: "-", note: G t_reached}
samples: {value: 933, unit: "-"}
steps: {value: 150808, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 150809, unit: "-"}
wall_time: {value: 88.483026343999995, unit: s}
output_time: {value: 0.87390908499999886, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.2132374468143345e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1704.3720839033692, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6695, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3978, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 18, unit: "-", note: final}
largest_aggregate: {value: 2101, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 17456497.593483895, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.48e-06, unit: s}
smooth_window: {value: 2.9103830456733424e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.1485185171306846e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.7227777756960275e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.1698177684616419e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00011396902439024391, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -35.790476190476191, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 147927170.86834735, unit: s^-1}
growth_a: {value: -330.45170594483261, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 283727160.17494494, unit: s^-1}
