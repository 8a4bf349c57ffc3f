# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3605..3678 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 3678 of N = 3680 (at least 0.5 N needed)"}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 9.9160000000000006e-05, unit: s, note: simulated time reached}
strain_reached: {value: 39.664000000000001, unit: "-", note: G t_reached}
samples: {value: 2480, unit: "-"}
steps: {value: 346537, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 346538, unit: "-"}
wall_time: {value: 147.27169668499999, unit: s}
output_time: {value: 1.8885386509999977, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 6.7331335369954834e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2353.045478529451, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6337, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3678, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 21, unit: "-", note: final}
largest_aggregate: {value: 1426, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 1205451.444420777, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.24e-05, unit: s}
smooth_window: {value: 2.4790000000000002e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 9.272201293259017e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.3908301939888529e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.6019732165836452e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0015263991001181515, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -17.825715975331587, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 18276805.539394382, unit: s^-1}
growth_a: {value: -1745.7697233922377, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 84685790.705109209, unit: s^-1}
