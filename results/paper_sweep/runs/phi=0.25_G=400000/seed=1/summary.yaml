# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 2458..2484 over the last 2.5e-05 s (tolerance 0.02 of max n_p), after rising by 2484 of N = 2487 (at least 0.5 N needed)"}
N: {value: 2487, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00022304000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 89.216000000000008, unit: "-", note: G t_reached}
samples: {value: 5577, unit: "-"}
steps: {value: 693364, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 693365, unit: "-"}
wall_time: {value: 199.35499594000001, unit: s}
output_time: {value: 4.3532271429999971, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.1188081790893693e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3478.0367390877036, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 4238, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 2484, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 38, unit: "-", note: final}
largest_aggregate: {value: 281, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 286762.47911981901, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 2.7880000000000001e-05, unit: s}
smooth_window: {value: 5.5760000000000001e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.8294705569049353e-19, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 7.244205835357405e-12, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 9.258903281409651e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0043363413645214855, unit: s, note: eq 25}
Pe: {value: 114.47826411215067, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 5.3333333333333316e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 4.0000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -0.42341095877803586, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 2024287.9059350481, unit: s^-1}
growth_a: {value: -2722.0125220715936, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 31418580.387392517, unit: s^-1}
