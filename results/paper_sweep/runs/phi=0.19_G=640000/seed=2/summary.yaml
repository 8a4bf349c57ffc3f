# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 1867..1880 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 1880 of N = 1890 (at least 0.5 N needed)"}
N: {value: 1890, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00012104000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 77.465600000000009, unit: "-", note: G t_reached}
samples: {value: 3027, unit: "-"}
steps: {value: 411448, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 411449, unit: "-"}
wall_time: {value: 107.360336954, unit: s}
output_time: {value: 2.434538928000002, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.1274182201184898e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3832.4022788442858, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3205, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1880, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 49, unit: "-", note: final}
largest_aggregate: {value: 127, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 927417.86685384344, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.5160000000000001e-05, unit: s}
smooth_window: {value: 3.0260000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.7044603397798312e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.0566905096697471e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.610489547909092e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0010189581565921324, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -16.210486055776894, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 8998089.5694331098, unit: s^-1}
growth_a: {value: -563.10922680444492, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 29948134.789369509, unit: s^-1}
