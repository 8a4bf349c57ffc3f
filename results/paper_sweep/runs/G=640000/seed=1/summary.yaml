# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 3900..3978 over the last 1.563e-05 s (tolerance 0.02 of max n_p), after rising by 3978 of N = 3979 (at least 0.5 N needed)"}
N: {value: 3979, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 3.7160000000000003e-05, unit: s, note: simulated time reached}
strain_reached: {value: 23.782400000000003, unit: "-", note: G t_reached}
samples: {value: 930, unit: "-"}
steps: {value: 145784, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 145785, unit: "-"}
wall_time: {value: 84.938554960999994, unit: s}
output_time: {value: 0.93588816099999983, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.3749272656053805e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 1716.3465998089739, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 6759, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 3978, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 29, unit: "-", note: final}
largest_aggregate: {value: 971, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 19111748.735036407, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 1.48e-06, unit: s}
smooth_window: {value: 2.9103830456733424e-06, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 1.2574227561622528e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.8861341342433795e-10, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: true, unit: "-"}
t_c: {value: 1.764022526715401e-06, unit: s, note: two-line construction}
t_c11: {value: 0.00010409827104689644, unit: s, note: eq 25}
Pe: {value: 183.16522257944106, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 8.5333333333333313e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 6.4000000000000002e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -40.785897435897439, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 130015182.18623482, unit: s^-1}
growth_a: {value: -298.67720531710449, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 276210201.79372197, unit: s^-1}
