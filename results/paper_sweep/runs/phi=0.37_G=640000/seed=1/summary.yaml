# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3605..3678 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3678 of N = 3680 (at least 0.5 N needed)"}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 4.1640000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 26.6496, unit: "-", note: G t_reached}
samples: {value: 1042, unit: "-"}
steps: {value: 163045, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 163046, unit: "-"}
wall_time: {value: 289.22626180100002, unit: s}
output_time: {value: 1.7060808080000009, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.4397032876858913e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 563.7282001458841, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6197, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3678, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 30, unit: "-", note: final}
largest_aggregate: {value: 882, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 13859691.033604076, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.84e-06, unit: s}
smooth_window: {value: 3.6379788070916782e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.0660723475901053e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.5991085213851583e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 3.2515874895174598e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00013275909221488081, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -38.992021276595743, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 103899745.60592045, unit: s^-1}
growth_a: {value: -423.05385779068445, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 222014924.03868163, unit: s^-1}
