# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: plateau, unit: "-", note: "run.stop: n_p stayed within 4779..4874 over the last 1.111e-05 s (tolerance 0.02 of max n_p), after rising by 4874 of N = 4874 (at least 0.5 N needed)"}
N: {value: 4874, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 1.696e-05, unit: s, note: simulated time reached}
strain_reached: {value: 15.263999999999999, unit: "-", note: G t_reached}
samples: {value: 425, unit: "-"}
steps: {value: 75264, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 75265, unit: "-"}
wall_time: {value: 114.996754717, unit: s}
output_time: {value: 0.88207016299999963, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 1.4748242280173494e-07, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 654.48803477298213, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 8259, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 4874, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 0, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 11, unit: "-", note: final}
largest_aggregate: {value: 3351, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 155833333.33333331, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 3.2000000000000001e-07, unit: s}
smooth_window: {value: 3.9062499999999626e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 6.8331047395974307e-17, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 1.0249657109396147e-09, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -2.561e-07 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -2.5613241965592817e-07, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 1.5638502673796791e-05, unit: s, note: eq 25}
Pe: {value: 257.57609425233903, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 1.1999999999999998e-15, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 8.9999999999999995e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: -41.363636363636367, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 559242424.24242425, unit: s^-1}
growth_a: {value: 136.56399766218601, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 1253912916.4231443, unit: s^-1}
