# Installation: the program, the core library, the plug-in API headers and a
# CMake package configuration, so that a plug-in builds against an installed
# coagulum with find_package(coagulum) (docs/plugins-authoring.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(COAGULUM_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/coagulum")
set(COAGULUM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/coagulum")

# The library's file name carries the version, its SONAME the part of it that
# promises binary compatibility: the major version, or before 1.0 the minor one
# too (0.1 and 0.2 are different ABIs; a plug-in built against one is refused by
# the loader under the other rather than crashing).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(COAGULUM_SOVERSION "0.${PROJECT_VERSION_MINOR}")
else()
  set(COAGULUM_SOVERSION "${PROJECT_VERSION_MAJOR}")
endif()
# The API headers are C++20: a plug-in project gets that from coagulum::core.
target_compile_features(coagulum_core PUBLIC cxx_std_20)
set_target_properties(coagulum_core PROPERTIES
  VERSION "${PROJECT_VERSION}" SOVERSION "${COAGULUM_SOVERSION}" EXPORT_NAME core)
# The installed program finds the installed library next to it, wherever the
# prefix is.
set_target_properties(coagulum PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS coagulum_core coagulum EXPORT coagulumTargets
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# The headers a plug-in may include, under the same paths as in the source tree
# ("framework/api/terms.hpp"): the plug-in API, the engine (an integrator
# advances the engine's Scene) and the integration support. Whole directories,
# so that a header added there is installed without an edit here. The
# configuration, the file formats, the application layer and the command line
# are not part of the plug-in API.
install(DIRECTORY framework/api framework/engine framework/integrate
  DESTINATION "${COAGULUM_INSTALL_INCLUDEDIR}/framework"
  FILES_MATCHING PATTERN "*.hpp")

install(EXPORT coagulumTargets NAMESPACE coagulum:: DESTINATION "${COAGULUM_INSTALL_CMAKEDIR}")
configure_package_config_file(cmake/coagulumConfig.cmake.in
  "${PROJECT_BINARY_DIR}/cmake/coagulumConfig.cmake"
  INSTALL_DESTINATION "${COAGULUM_INSTALL_CMAKEDIR}")
# Which installed versions satisfy find_package(coagulum X.Y): those of the same
# major version, no older than X.Y, in semantic versioning's sense. A newer
# major version is refused (AnyNewerVersion would accept it) because the
# plug-in interfaces are C++ classes and change incompatibly there. Before 1.0
# the minor version plays the major's role (as for the SONAME above), so 0.x
# accepts only 0.x itself.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(COAGULUM_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(COAGULUM_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/coagulumConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY ${COAGULUM_VERSION_COMPATIBILITY})
install(FILES "${PROJECT_BINARY_DIR}/cmake/coagulumConfig.cmake"
  "${PROJECT_BINARY_DIR}/cmake/coagulumConfigVersion.cmake"
  DESTINATION "${COAGULUM_INSTALL_CMAKEDIR}")

# The same package for the build tree, without installing:
#   cmake -S my_plugin -B build-my -Dcoagulum_DIR=/path/to/coagulum/build
# (the headers then come from the source tree).
export(EXPORT coagulumTargets NAMESPACE coagulum::
  FILE "${PROJECT_BINARY_DIR}/coagulumTargets.cmake")
configure_package_config_file(cmake/coagulumConfig.cmake.in
  "${PROJECT_BINARY_DIR}/coagulumConfig.cmake"
  INSTALL_DESTINATION "${PROJECT_BINARY_DIR}" INSTALL_PREFIX "${PROJECT_BINARY_DIR}")
configure_file("${PROJECT_BINARY_DIR}/cmake/coagulumConfigVersion.cmake"
  "${PROJECT_BINARY_DIR}/coagulumConfigVersion.cmake" COPYONLY)
