# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 1877..1886 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 1886 of N = 1890 (at least 0.5 N needed)"}
N: {value: 1890, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.00013268000000000001, unit: s, note: simulated time reached}
strain_reached: {value: 84.915200000000013, unit: "-", note: G t_reached}
samples: {value: 3318, unit: "-"}
steps: {value: 453716, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 453717, unit: "-"}
wall_time: {value: 119.20361199, unit: s}
output_time: {value: 2.4793622510000013, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.1130535206528017e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 3806.2269458585051, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3152, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 1886, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 50, unit: "-", note: final}
largest_aggregate: {value: 106, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 895269.07216821774, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.3560000000000001e-05, unit: s}
smooth_window: {value: 2.7105054312137353e-05, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 2.6107106468890196e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 3.9160659703335296e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 2.8252500348420915e-05, unit: s, note: two-line construction}
t_c11: {value: 0.0010555485824070084, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -5.8801843317972349, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 6359564.5032041864, unit: s^-1}
growth_a: {value: -633.56239304436281, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 28576437.380710334, unit: s^-1}
