# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4249..4277 over the last 5e-05 s (tolerance 0.02 of max n_p), after rising by 4277 of N = 4277 (at least 0.5 N needed)"}
N: {value: 4277, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00036571999999999999, unit: s, note: simulated time reached}
strain_reached: {value: 73.143999999999991, unit: "-", note: G t_reached}
samples: {value: 9144, unit: "-"}
steps: {value: 1175150, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1175151, unit: "-"}
wall_time: {value: 521.42008312600001, unit: s}
output_time: {value: 7.7862460229999986, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 7.0139223983749883e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 2253.7490174041254, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 7767, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4277, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 5, unit: "-", note: final}
largest_aggregate: {value: 3898, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 45377.246837274215, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 7.8679999999999999e-05, unit: s}
smooth_window: {value: 9.1429999999999997e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.5839756033937839e-20, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.8759634050906763e-13, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 0.00012856656547068174, unit: s, note: two-line construction}
t_c11: {value: 0.047127142985752331, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -24.593143465473766, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 1114568.2119122869, unit: s^-1}
growth_a: {value: -3462.1728336243323, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 27852310.466859292, unit: s^-1}
