# Builds the example plug-in as a project of its own, against an installed
# coagulum (docs/plugins-authoring.md):
#   cmake -S examples/example_force -B build-example -DCMAKE_PREFIX_PATH=/where/coagulum/is
#   cmake --build build-example          # -> build-example/libexample_force.so
# or against a coagulum build tree: -Dcoagulum_DIR=/path/to/coagulum/build.
cmake_minimum_required(VERSION 3.25)
project(example_force LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(coagulum REQUIRED)

# A MODULE library: only ever loaded at run time (by `plugins:` in a scenario or
# `coagulum plugins --load`), never linked to.
add_library(example_force MODULE example_force.cpp)
target_link_libraries(example_force PRIVATE coagulum::core)
