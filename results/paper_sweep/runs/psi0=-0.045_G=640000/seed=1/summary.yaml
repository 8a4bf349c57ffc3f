# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3899..3977 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 5.2880000000000002e-05, unit: s, note: simulated time reached}
strain_reached: {value: 33.843200000000003, unit: "-", note: G t_reached}
samples: {value: 1323, unit: "-"}
steps: {value: 202996, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 202997, unit: "-"}
wall_time: {value: 249.79018431599999, unit: s}
output_time: {value: 3.171295610000004, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.1169766996570026e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 812.66604032445696, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6744, unit: "-", note: final}
h_bond: {value: 2.4398084814523647e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 16, unit: "-", note: final}
largest_aggregate: {value: 1410, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 3387553.6519458112, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.5600000000000001e-06, unit: s}
smooth_window: {value: 1.110223024625146e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.2287793276961437e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.3431689915442161e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.1412257263157023e-05, unit: s, note: two-line construction}
t_c11: {value: 0.00058729697132833044, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -25.863386155129273, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 50726763.043276802, unit: s^-1}
growth_a: {value: -1553.0286626741631, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 184544748.50433776, unit: s^-1}
