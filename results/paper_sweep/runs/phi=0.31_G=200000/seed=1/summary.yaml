# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: t_end, unit: "-", note: reached run.t_end}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.001, unit: s, note: simulated time reached}
strain_reached: {value: 200, unit: "-", note: G t_reached}
samples: {value: 25001, unit: "-"}
steps: {value: 2033207, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 2033208, unit: "-"}
wall_time: {value: 236.183819941, unit: s}
output_time: {value: 14.099621491999882, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.2339902887920325e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 8608.578693103982, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 1973, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1198, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 6, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 12, unit: "-", note: final}
largest_aggregate: {value: 397, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 5357142.8571435567, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 0.00072975999999999998, unit: s}
smooth_window: {value: 3.1249999999983819e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 5.8672319276196781e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 8.8008478914295192e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: the run ends before n_p levels off (no plateau after the growth window)}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: 0.00087810165518611505, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 0.00028783999999996241, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -3.2032518201790259, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 30861.092900173557, unit: s^-1}
growth_a: {value: -8462.9760608561701, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 9665022.1938070245, unit: s^-1}
