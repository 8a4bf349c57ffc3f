# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3898..3977 over the last 0.0001563 s (tolerance 0.02 of max n_p), after rising by 3977 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00081143999999999997, unit: s, note: simulated time reached}
strain_reached: {value: 51.932159999999996, unit: "-", note: G t_reached}
samples: {value: 20287, unit: "-"}
steps: {value: 2358708, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 2358709, unit: "-"}
wall_time: {value: 934.98238478999997, unit: s}
output_time: {value: 13.638199638000044, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 8.678666178104008e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2522.7298806594877, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7083, unit: "-", note: final}
h_bond: {value: 2.6009271939352859e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3977, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 2, unit: "-", note: final}
largest_aggregate: {value: 3734, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 43769.806271707806, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 0.00029552000000000002, unit: s}
smooth_window: {value: 0.00020285999999999999, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.8797548147942331e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 4.3196322221913511e-13, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00034231682432409277, unit: s, note: two-line construction}
t_c11: {value: 0.045453708148714959, unit: s, note: eq 25}
Pe: {value: 18.316522257944108, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333311e-17, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.3999999999999996e-10, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -18.02907212100811, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 463582.84889351472, unit: s^-1}
growth_a: {value: -4496.0997231919091, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 13545238.008299967, unit: s^-1}
