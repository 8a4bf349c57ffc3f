# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2444..2481 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 2481 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 7.8400000000000008e-05, unit: s, note: simulated time reached}
strain_reached: {value: 50.176000000000002, unit: "-", note: G t_reached}
samples: {value: 1961, unit: "-"}
steps: {value: 279967, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 279968, unit: "-"}
wall_time: {value: 84.500705281999998, unit: s}
output_time: {value: 1.3415123509999984, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 9.2780290695041648e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3313.1912812523879, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4125, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2481, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 48, unit: "-", note: final}
largest_aggregate: {value: 354, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 4187032.1023792881, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 7.3599999999999998e-06, unit: s}
smooth_window: {value: 1.3877787807814325e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 7.0515320976868333e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.0577298146530252e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.2881161843731378e-05, unit: s, note: two-line construction}
t_c11: {value: 0.00029698840839872687, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -18.159949222469056, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 24076623.667556517, unit: s^-1}
growth_a: {value: -457.82328267350834, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 58208896.733048789, unit: s^-1}
