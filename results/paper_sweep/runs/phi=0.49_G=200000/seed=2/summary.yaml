# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4777..4874 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 4874 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00031388, unit: s, note: simulated time reached}
strain_reached: {value: 62.775999999999996, unit: "-", note: G t_reached}
samples: {value: 7848, unit: "-"}
steps: {value: 899275, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 899276, unit: "-"}
wall_time: {value: 994.00047944999994, unit: s}
output_time: {value: 16.427413546999993, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.1577449557537034e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 904.70278293787806, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8777, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4874, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 3, unit: "-", note: final}
largest_aggregate: {value: 4773, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 164394.49149827744, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 4.5720000000000003e-05, unit: s}
smooth_window: {value: 7.8469999999999999e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 7.2085012557470959e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.0812751883620646e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00017721605897665665, unit: s, note: two-line construction}
t_c11: {value: 0.01482409767985161, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -14.163683904195702, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 814419.04900004005, unit: s^-1}
growth_a: {value: -12273.162517284094, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 69989858.928264514, unit: s^-1}
