# The fuzz targets (docs/fuzzing.md). Their code is one library; libFuzzer
# executables (COAGULUM_FUZZ, clang) and the corpus replay of the test suite
# link it.
set(COAGULUM_FUZZ_TARGETS scenario set sweep trajectory checkpoint)
add_library(coagulum_fuzz_targets OBJECT support.cpp no_dlopen.cpp scenario.cpp set.cpp sweep.cpp
  trajectory.cpp checkpoint.cpp)
target_include_directories(coagulum_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coagulum_fuzz_targets PUBLIC coagulum_app)

if(COAGULUM_FUZZ)
  foreach(t ${COAGULUM_FUZZ_TARGETS})
    add_executable(fuzz_${t} libfuzzer.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE COAGULUM_FUZZ_TARGET=${t})
    target_link_libraries(fuzz_${t} PRIVATE coagulum_fuzz_targets)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  list(TRANSFORM COAGULUM_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_exes)
  add_custom_target(fuzz DEPENDS ${fuzz_exes})
endif()

if(COAGULUM_TESTS)
  add_executable(test_fuzz_corpus replay.cpp $<TARGET_OBJECTS:coagulum_test_main>)
  target_link_libraries(test_fuzz_corpus PRIVATE coagulum_fuzz_targets doctest::doctest)
  target_compile_definitions(test_fuzz_corpus PRIVATE
    COAGULUM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  doctest_discover_tests(test_fuzz_corpus WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
