# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4265..4277 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 4277 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00050883999999999999, unit: s, note: simulated time reached}
strain_reached: {value: 101.768, unit: "-", note: G t_reached}
samples: {value: 12722, unit: "-"}
steps: {value: 1441772, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1441773, unit: "-"}
wall_time: {value: 863.18106001900003, unit: s}
output_time: {value: 15.882654598000014, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 5.8949393536137088e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1670.3007825128418, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7730, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4277, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 6, unit: "-", note: final}
largest_aggregate: {value: 3795, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 23785.492680998424, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 0.00023408000000000001, unit: s}
smooth_window: {value: 0.00012721, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.3544482551531824e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.0316723827297741e-13, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00027832186900145705, unit: s, note: two-line construction}
t_c11: {value: 0.089907744551719501, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -11.976778609780581, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 276675.07841393485, unit: s^-1}
growth_a: {value: -7624.147087876393, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 27626916.497016799, unit: s^-1}
