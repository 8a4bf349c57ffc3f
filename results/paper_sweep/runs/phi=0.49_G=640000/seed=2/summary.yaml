# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4777..4874 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 4874 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.72e-05, unit: s, note: simulated time reached}
strain_reached: {value: 17.408000000000001, unit: "-", note: G t_reached}
samples: {value: 681, unit: "-"}
steps: {value: 113634, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 113635, unit: "-"}
wall_time: {value: 168.73592321500001, unit: s}
output_time: {value: 1.4899981800000008, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.6119863205028541e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 673.44284391184317, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8333, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4874, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 8, unit: "-", note: final}
largest_aggregate: {value: 4708, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 90714285.714285716, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 3.9999999999999998e-07, unit: s}
smooth_window: {value: 6.1035156249999419e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.9777126138833021e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 5.9665689208249542e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.2610955239409136e-07, unit: s, note: two-line construction}
t_c11: {value: 2.6864566929133852e-05, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -44.942857142857143, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 298007518.79699248, unit: s^-1}
growth_a: {value: -114.18142495068082, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 604224425.93210649, unit: s^-1}
