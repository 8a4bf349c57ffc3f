# Builds the example plug-in as a project of its own, against a coagulum build
# tree (docs/plugins-authoring.md):
#   cmake -S examples/example_force -B build-example -DCOAGULUM_BUILD_DIR=$PWD/build
#   cmake --build build-example
cmake_minimum_required(VERSION 3.25)
project(example_force LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(COAGULUM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "the coagulum source tree")
set(COAGULUM_BUILD_DIR "" CACHE PATH "a coagulum build tree (holding libcoagulum_core.so)")
find_library(COAGULUM_CORE coagulum_core PATHS "${COAGULUM_BUILD_DIR}" NO_DEFAULT_PATH REQUIRED)

add_library(coagulum::core SHARED IMPORTED)
set_target_properties(coagulum::core PROPERTIES
  IMPORTED_LOCATION "${COAGULUM_CORE}"
  INTERFACE_INCLUDE_DIRECTORIES "${COAGULUM_SOURCE_DIR}")

add_library(example_force MODULE example_force.cpp)
target_link_libraries(example_force PRIVATE coagulum::core)
