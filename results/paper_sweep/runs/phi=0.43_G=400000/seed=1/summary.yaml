# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4190..4275 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 4275 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 7.1440000000000007e-05, unit: s, note: simulated time reached}
strain_reached: {value: 28.576000000000004, unit: "-", note: G t_reached}
samples: {value: 1787, unit: "-"}
steps: {value: 264065, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 264066, unit: "-"}
wall_time: {value: 165.449240917, unit: s}
output_time: {value: 1.6226447749999993, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.3179406326704704e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1596.0484226849492, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7448, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4275, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 3, unit: "-", note: final}
largest_aggregate: {value: 4154, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 1790920.6260829188, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 8.9600000000000006e-06, unit: s}
smooth_window: {value: 1.7860000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.0198272323590282e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.5297408485385426e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.4528212316655993e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0011940786034037158, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -29.674306086070793, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 40533988.715103269, unit: s^-1}
growth_a: {value: -1777.0663834073134, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 160809769.32975811, unit: s^-1}
