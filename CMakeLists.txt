cmake_minimum_required(VERSION 3.25)
project(coagulum VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COAGULUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COAGULUM_OPENMP "Use OpenMP" ON)
option(COAGULUM_TESTS "Build the tests" ON)
option(COAGULUM_BENCH "Build the benchmark harness (bench/)" ON)
option(COAGULUM_FUZZ "Build the libFuzzer targets (tests/fuzz/; clang only)" OFF)

if(COAGULUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COAGULUM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "COAGULUM_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # The whole core instrumented for coverage; the fuzz targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# Arithmetic as written: no multiply and add fused into one rounding, even
# where the target has FMA (-march=native, the pair loop's vector passes), so
# that a result does not depend on the instructions a build may use.
add_compile_options(-ffp-contract=off)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS graph)
find_package(fmt REQUIRED CONFIG)
find_package(spdlog 1.10 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode arkode nvecserial sunnonlinsolfixedpoint)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "coagulum needs the serial HDF5 (libhdf5-dev), found a parallel one")
endif()
find_package(Threads REQUIRED)
if(COAGULUM_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# The layers (docs/architecture.md). coagulum_core: the plug-in API, the
# scenario configuration, the engine, the integration support, the analysis and
# the file formats, with the built-in plug-ins, in one shared library, so that
# the plug-ins' self-registration runs when it loads and out-of-tree plug-ins
# link against the very registry the program uses.
set(COAGULUM_CORE_LAYERS api config engine integrate analysis io)
set(COAGULUM_CORE_SOURCES)
foreach(layer ${COAGULUM_CORE_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS framework/${layer}/*.cpp)
  list(APPEND COAGULUM_CORE_SOURCES ${layer_sources})
endforeach()
file(GLOB COAGULUM_PLUGIN_SOURCES CONFIGURE_DEPENDS plugins/*.cpp)
add_library(coagulum_core SHARED ${COAGULUM_CORE_SOURCES} ${COAGULUM_PLUGIN_SOURCES})
add_library(coagulum::core ALIAS coagulum_core)
# Includes are written from the tree's root ("framework/api/terms.hpp"); the
# installed headers keep those paths under include/coagulum.
target_include_directories(coagulum_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/coagulum>)
target_compile_definitions(coagulum_core PUBLIC COAGULUM_VERSION="${PROJECT_VERSION}")
target_link_libraries(coagulum_core PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog fmt::fmt
  Boost::graph Boost::headers Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint
  hdf5::hdf5 hdf5::hdf5_cpp)
if(COAGULUM_OPENMP)
  target_link_libraries(coagulum_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# coagulum_app: what the program does with the core (run, analyze, sweep, pec,
# the console), on top of it.
file(GLOB COAGULUM_APP_SOURCES CONFIGURE_DEPENDS framework/app/*.cpp)
add_library(coagulum_app STATIC ${COAGULUM_APP_SOURCES})
target_link_libraries(coagulum_app PUBLIC coagulum_core)

# The command line; MPI (the distribution of `coagulum sweep` over ranks) only here.
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(coagulum cli/main.cpp cli/mpi/sweep_mpi.cpp)
target_link_libraries(coagulum PRIVATE coagulum_app CLI11::CLI11 MPI::MPI_CXX)

# `cmake --install` and `cpack -G DEB` (docs/plugins-authoring.md).
include(cmake/install.cmake)
include(cmake/package.cmake)

if(COAGULUM_BENCH)
  add_subdirectory(bench)
endif()

if(COAGULUM_TESTS)
  enable_testing()
  find_package(doctest 2.4 REQUIRED CONFIG)
  include(doctest)
  # An out-of-tree plug-in, built like a user would build one.
  add_library(example_force MODULE examples/example_force/example_force.cpp)
  target_link_libraries(example_force PRIVATE coagulum_core)
  set_target_properties(example_force PROPERTIES PREFIX "lib" OUTPUT_NAME "example_force")
  add_library(duplicate_vdw MODULE tests/plugins/duplicate_vdw.cpp)
  target_link_libraries(duplicate_vdw PRIVATE coagulum_core)
  set_target_properties(duplicate_vdw PROPERTIES PREFIX "lib")
  add_library(load_marker MODULE tests/plugins/load_marker.cpp)
  target_link_libraries(load_marker PRIVATE coagulum_core)
  set_target_properties(load_marker PROPERTIES PREFIX "lib")

  # One executable per test file (tests/test_*.cpp), every doctest case its own
  # CTest entry.
  add_library(coagulum_test_main OBJECT tests/main.cpp)
  target_link_libraries(coagulum_test_main PUBLIC doctest::doctest)
  file(GLOB COAGULUM_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.cpp)
  foreach(src ${COAGULUM_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} $<TARGET_OBJECTS:coagulum_test_main>)
    target_link_libraries(${name} PRIVATE coagulum_app doctest::doctest)
    target_compile_definitions(${name} PRIVATE
      COAGULUM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      COAGULUM_EXAMPLE_PLUGIN="$<TARGET_FILE:example_force>"
      COAGULUM_DUPLICATE_PLUGIN="$<TARGET_FILE:duplicate_vdw>"
      COAGULUM_MARKER_PLUGIN="$<TARGET_FILE:load_marker>"
      COAGULUM_EXE="$<TARGET_FILE:coagulum>")
    add_dependencies(${name} example_force duplicate_vdw load_marker coagulum)
    doctest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endforeach()

  # The installed package: examples/example_force built against `cmake --install`
  # in a temporary prefix and loaded by the installed program; the Debian package
  # and its contents. The plug-in is compiled with the flags the core was
  # compiled with (the sanitizers' included), by the same compiler.
  get_directory_property(coagulum_compile_options COMPILE_OPTIONS)
  get_directory_property(coagulum_link_options LINK_OPTIONS)
  list(JOIN coagulum_compile_options " " coagulum_compile_options)
  list(JOIN coagulum_link_options " " coagulum_link_options)
  set(coagulum_plugin_cmake_args
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS} ${coagulum_compile_options}"
    "-DCMAKE_MODULE_LINKER_FLAGS=${CMAKE_MODULE_LINKER_FLAGS} ${coagulum_link_options}")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND coagulum_plugin_cmake_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  # The layers of docs/architecture.md: no include reaches a layer it is not built on.
  add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers
    ${CMAKE_CURRENT_SOURCE_DIR})
  # Every doctest case reaches CTest: no ',' or ';' in a case's name.
  add_test(NAME test_names COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_test_names)
  add_test(NAME install_find_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_install.sh
      ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_COMMAND} ${coagulum_plugin_cmake_args})
  add_test(NAME install_debian_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_deb.sh
      ${CMAKE_BINARY_DIR} ${CMAKE_CPACK_COMMAND})
  # Both install from the build directory (cmake --install writes its manifest
  # there): one at a time. A system without dpkg skips the package test.
  set_tests_properties(install_find_package install_debian_package PROPERTIES
    RESOURCE_LOCK coagulum_install TIMEOUT 600)
  set_tests_properties(install_debian_package PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The fuzz targets: libFuzzer executables (COAGULUM_FUZZ), and with the tests a
# replay of every corpus input through each target.
if(COAGULUM_FUZZ OR COAGULUM_TESTS)
  add_subdirectory(tests/fuzz)
endif()
