# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2429..2477 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 2477 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 7.9359999999999999e-05, unit: s, note: simulated time reached}
strain_reached: {value: 50.790399999999998, unit: "-", note: G t_reached}
samples: {value: 1985, unit: "-"}
steps: {value: 278448, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 278449, unit: "-"}
wall_time: {value: 100.921204219, unit: s}
output_time: {value: 1.6558000339999999, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 7.8635605484639305e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2759.0633916314068, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4053, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2477, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 52, unit: "-", note: final}
largest_aggregate: {value: 337, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 3125184.769331011, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 8.6799999999999999e-06, unit: s}
smooth_window: {value: 1.7347234759767905e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 5.263236625202107e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 7.8948549378031626e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.5187205466774097e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0003978964738991059, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -16.343465045592705, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 22466816.820100151, unit: s^-1}
growth_a: {value: -600.73330069453641, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 60945906.138240099, unit: s^-1}
