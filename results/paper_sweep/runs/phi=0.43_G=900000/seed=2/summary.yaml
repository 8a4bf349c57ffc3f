# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4193..4277 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 4277 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 2.012e-05, unit: s, note: simulated time reached}
strain_reached: {value: 18.108000000000001, unit: "-", note: G t_reached}
samples: {value: 504, unit: "-"}
steps: {value: 82553, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 82554, unit: "-"}
wall_time: {value: 77.618914556999997, unit: s}
output_time: {value: 0.95247369200000043, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 2.5921516829798922e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1063.5680809395578, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7226, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4277, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 2, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 23, unit: "-", note: final}
largest_aggregate: {value: 1495, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 66535087.719298244, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 7.6000000000000003e-07, unit: s}
smooth_window: {value: 7.6293945312499274e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 3.7887940635285013e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 5.6831910952927532e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -1.024e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -1.0238700448515191e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 3.2140936058009229e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -36.766666666666666, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 344642857.14285713, unit: s^-1}
growth_a: {value: 3.0825085414392106, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 733844352.08340669, unit: s^-1}
