# coagulum-bench: the benchmark harness (bench/run drives it). Not a test.
add_executable(coagulum-bench coagulum_bench.cpp)
target_link_libraries(coagulum-bench PRIVATE coagulum_app CLI11::CLI11)
# brownian-accuracy: the thermal scheme against the step size (scripts/brownian_accuracy).
add_executable(brownian-accuracy brownian_accuracy.cpp)
target_link_libraries(brownian-accuracy PRIVATE coagulum_app)
