# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 1858..1883 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 1883 of N = 1890 (at least 0.5 N needed)"}
N: {value: 1890, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 6.5680000000000008e-05, unit: s, note: simulated time reached}
strain_reached: {value: 59.112000000000009, unit: "-", note: G t_reached}
samples: {value: 1643, unit: "-"}
steps: {value: 237713, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 237714, unit: "-"}
wall_time: {value: 74.002131759999997, unit: s}
output_time: {value: 1.2733743120000001, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 8.8754199964144393e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3212.2453008642897, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3096, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1883, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 66, unit: "-", note: final}
largest_aggregate: {value: 163, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 1782272.1888412987, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 5.5600000000000001e-06, unit: s}
smooth_window: {value: 1.110223024625146e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 5.1973167885642034e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 7.7959751828463078e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.1157239362346008e-05, unit: s, note: two-line construction}
t_c11: {value: 0.00053022204235502835, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -10.66057490957548, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 26283142.30623519, unit: s^-1}
growth_a: {value: -325.10150614807736, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 54465824.511628434, unit: s^-1}
