# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4192..4277 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 4277 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.2639999999999999e-05, unit: s, note: simulated time reached}
strain_reached: {value: 20.889599999999998, unit: "-", note: G t_reached}
samples: {value: 817, unit: "-"}
steps: {value: 128827, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 128828, unit: "-"}
wall_time: {value: 153.87589098000001, unit: s}
output_time: {value: 1.7306955250000005, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.1211899922803616e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 837.21367382200413, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7283, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4277, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 21, unit: "-", note: final}
largest_aggregate: {value: 1793, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 25206019.871420223, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.1999999999999999e-06, unit: s}
smooth_window: {value: 2.3283064365386738e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.4353391830926955e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 2.1530087746390435e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.8315705586720441e-06, unit: s, note: two-line construction}
t_c11: {value: 8.4840844009042947e-05, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -38.488636363636367, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 166967558.6510264, unit: s^-1}
growth_a: {value: -447.69480889833324, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 390385745.07971978, unit: s^-1}
