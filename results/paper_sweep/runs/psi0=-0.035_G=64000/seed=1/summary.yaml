# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: t_end, unit: "-", note: reached run.t_end}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.001, unit: s, note: simulated time reached}
strain_reached: {value: 64, unit: "-", note: G t_reached}
samples: {value: 25001, unit: "-"}
steps: {value: 1000000, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1000001, unit: "-"}
wall_time: {value: 223.67093829800001, unit: s}
output_time: {value: 33.55367155199994, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.470853511901871e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 4470.8535119018707, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 0, unit: "-", note: final}
h_bond: {value: 2.5514096413803646e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 0, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 0, unit: "-", note: final}
largest_aggregate: {value: 1, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 0, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 8.0000000000000002e-08, unit: s}
smooth_window: {value: 1.5999999999991715e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 0, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 0, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: no aggregates formed (n_p = 0 throughout)}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: ~, unit: s, note: undefined; intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: ~, unit: s, note: infinite; eq 25}
Pe: {value: 18.316522257944108, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333311e-17, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.3999999999999996e-10, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: ~, unit: "-", note: undefined; lag line n_p = a + b t}
lag_b: {value: ~, unit: s^-1, note: undefined}
growth_a: {value: ~, unit: "-", note: undefined; growth line n_p = a + b t}
growth_b: {value: ~, unit: s^-1, note: undefined}
