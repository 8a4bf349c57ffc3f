# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3897..3976 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 3976 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00018316, unit: s, note: simulated time reached}
strain_reached: {value: 36.631999999999998, unit: "-", note: G t_reached}
samples: {value: 4580, unit: "-"}
steps: {value: 606692, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 606693, unit: "-"}
wall_time: {value: 658.79997010399995, unit: s}
output_time: {value: 6.8350708890000167, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.7802065621084629e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 920.90471695714552, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6970, unit: "-", note: final}
h_bond: {value: 2.5514096413803646e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3976, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 7, unit: "-", note: final}
largest_aggregate: {value: 2862, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 748258.46877961757, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.696e-05, unit: s}
smooth_window: {value: 3.3881317890171688e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.9230305357131484e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 7.3845458035697239e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 5.6740204249811294e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0026588406052320429, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -4.891172872772688, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 5888176.5943611795, unit: s^-1}
growth_a: {value: -3009.9357593687851, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 58849645.912759103, unit: s^-1}
