# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4775..4872 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 4872 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00026936000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 53.872, unit: "-", note: G t_reached}
samples: {value: 6735, unit: "-"}
steps: {value: 825618, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 825619, unit: "-"}
wall_time: {value: 940.81440068300003, unit: s}
output_time: {value: 14.59335200100001, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.8630514138012089e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 877.55672043351876, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8860, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4872, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 4, unit: "-", note: final}
largest_aggregate: {value: 4551, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 189098.38093953425, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 3.3680000000000003e-05, unit: s}
smooth_window: {value: 6.7340000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 8.29173717464042e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.2437605761960631e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.0001392268857320956, unit: s, note: two-line construction}
t_c11: {value: 0.012887471526153627, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -18.389633625718588, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 1223104.7433324985, unit: s^-1}
growth_a: {value: -10115.748344009011, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 73747593.510630816, unit: s^-1}
