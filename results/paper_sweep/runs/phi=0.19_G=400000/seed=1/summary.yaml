# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 1888..1890 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 1890 of N = 1890 (at least 0.5 N needed)"}
N: {value: 1890, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00044336000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 177.34399999999999, unit: "-", note: G t_reached}
samples: {value: 11085, unit: "-"}
steps: {value: 1338080, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1338081, unit: "-"}
wall_time: {value: 380.10673902600001, unit: s}
output_time: {value: 15.51818218899998, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.1664092068877351e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3520.2743403833015, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3355, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1890, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 35, unit: "-", note: final}
largest_aggregate: {value: 276, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 97600.205545179735, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.5440000000000005e-05, unit: s}
smooth_window: {value: 0.00011084, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8461375878678896e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.2692063818018344e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00018698147251782201, unit: s, note: two-line construction}
t_c11: {value: 0.0096823566581788964, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -12.027271755207378, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 621958.28216611524, unit: s^-1}
growth_a: {value: -1959.0945486782105, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 11035114.466597276, unit: s^-1}
