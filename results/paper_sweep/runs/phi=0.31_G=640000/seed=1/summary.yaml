# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3020..3081 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3081 of N = 3084 (at least 0.5 N needed)"}
N: {value: 3084, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 5.5080000000000001e-05, unit: s, note: simulated time reached}
strain_reached: {value: 35.251200000000004, unit: "-", note: G t_reached}
samples: {value: 1378, unit: "-"}
steps: {value: 205079, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 205080, unit: "-"}
wall_time: {value: 149.764245606, unit: s}
output_time: {value: 2.0288845530000024, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 3.6777803525218261e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1369.3455281677986, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 5115, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3081, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 42, unit: "-", note: final}
largest_aggregate: {value: 588, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 5843528.7064771373, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 4.4800000000000003e-06, unit: s}
smooth_window: {value: 8.8817841970011676e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 6.3999297966987235e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 9.5998946950480856e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 7.0857791165314573e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00026388165053263144, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -30.726525821596244, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 61665828.303152248, unit: s^-1}
growth_a: {value: -443.73910624555606, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 119953360.78640197, unit: s^-1}
