# coagulum 0.1.0: results of a run
scenario: {value: paper_fig3, unit: "-"}
complete: {value: true, unit: "-"}
stop_reason: {value: t_end, unit: "-", note: reached run.t_end}
N: {value: 3680, unit: "-", note: particles}
t_end: {value: 0.001, unit: s}
t_reached: {value: 0.001, unit: s, note: simulated time reached}
strain_reached: {value: 200, unit: "-", note: G t_reached}
samples: {value: 25001, unit: "-"}
steps: {value: 1954025, unit: "-", note: accepted integrator steps}
rhs_evaluations: {value: 1954026, unit: "-"}
wall_time: {value: 214.61080102, unit: s}
output_time: {value: 13.764584149999919, unit: s, note: "of it, in the per-sample analysis, trajectory and checkpoints (this session)"}
sim_rate: {value: 4.6595977240996738e-06, unit: s s^-1, note: simulated per wall second}
steps_per_s: {value: 9104.9704428338664, unit: s^-1}
threads: {value: 1, unit: "-"}
contacts: {value: 3, unit: "-", note: final}
h_bond: {value: 2.4973769950433321e-10, unit: m, note: bond threshold on the surface gap}
n_p: {value: 6, unit: "-", note: "final: particles in aggregates of two or more"}
n_p2: {value: 6, unit: "-", note: "final: particles in doublets"}
n_aggregates: {value: 3, unit: "-", note: final}
largest_aggregate: {value: 2, unit: "-", note: final}
kinetics_applicable: {value: true, unit: "-"}
r11_max: {value: 5357142.8571429085, unit: s^-1, note: half the largest smoothed d n_p2/dt}
t_r11_max: {value: 4.596e-05, unit: s}
smooth_window: {value: 3.1249999999983819e-07, unit: s, note: width of the d n_p2/dt smoother used}
k11: {value: 4.1206559715096258e-18, unit: m^3 s^-1, note: eq 21-22}
beta: {value: 6.1809839572644403e-11, unit: m^2 s^-1, note: 2 A_T r11_max / N^2}
t_c_reached: {value: false, unit: "-", note: "the two lines intersect at t = -0.00135 s, before the run starts: no distinct lag phase"}
t_c: {value: ~, unit: s, note: not reached}
t_c_provisional: {value: -0.0013500927226140517, unit: s, note: intersection of the lines fitted so far; not the coagulation time}
t_c11: {value: 0.0003434666666666634, unit: s, note: eq 25}
Pe: {value: 57.239132056075334, unit: "-", note: 3 pi R_p^3 eta_F G / k_B T}
k11_smoluchowski: {value: 2.6666666666666658e-16, unit: m^3 s^-1, note: eq 24}
beta_2d: {value: 2.0000000000000001e-09, unit: m^2 s^-1, note: 4 G R_p^2}
lag_a: {value: 0, unit: "-", note: lag line n_p = a + b t}
lag_b: {value: 0, unit: s^-1}
growth_a: {value: 2.6167662265439366, unit: "-", note: growth line n_p = a + b t}
growth_b: {value: 1938.2122299551024, unit: s^-1}
