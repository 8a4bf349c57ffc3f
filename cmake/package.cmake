# The Debian package: `cpack -G DEB` in the build directory makes
# coagulum_<version>_<arch>.deb holding what `cmake --install` installs, under
# /usr.
set(COAGULUM_DEB_MAINTAINER "coagulum maintainers <maintainers@coagulum.invalid>"
  CACHE STRING "The Maintainer field of the Debian package")

set(CPACK_PACKAGE_NAME coagulum)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "discrete element simulation of the shear coagulation of colloidal dispersions")
set(CPACK_PACKAGE_DESCRIPTION
  "coagulum simulates how colloidal dispersions coagulate under shear: 2D particles in a linear shear flow interacting through DLVO forces joined to JKR adhesive contact, with dissipation, friction and hydrodynamic drag. Each interaction is a plug-in; the package also holds the plug-in API headers and the CMake package (find_package(coagulum)) to build plug-ins out of tree.")
set(CPACK_PACKAGE_CONTACT "${COAGULUM_DEB_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${COAGULUM_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)

# The run-time dependencies, Debian 12's package names: those of every library
# the program and libcoagulum_core.so are linked to. The linker may leave some
# of them out of a build (--as-needed), but which ones depends on the build
# (a sanitizer build keeps them all), so all are listed.
# tests/install/check_deb.sh checks that this covers what a build needs.
set(COAGULUM_DEB_DEPENDS libc6 libstdc++6 libgcc-s1 libyaml-cpp0.7 libspdlog1.10 libfmt9
  libboost-graph1.74.0 libboost-regex1.74.0 libhdf5-103-1 libhdf5-cpp-103-1
  libsundials-cvode6 libsundials-arkode5 libsundials-nvecserial6 libsundials-sunlinsol3
  libopenmpi3)
if(COAGULUM_OPENMP)
  list(APPEND COAGULUM_DEB_DEPENDS libgomp1)
endif()
list(JOIN COAGULUM_DEB_DEPENDS ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# Building a plug-in against the package (find_package(coagulum)) needs the
# headers of coagulum_core's public dependencies, and a C++ compiler.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
  "libeigen3-dev, libyaml-cpp-dev, libspdlog-dev, libfmt-dev, libboost-graph-dev, libboost-dev, g++, cmake")
# A sanitizer build also needs the compiler's sanitizer run-time libraries,
# whose package names depend on the compiler; dpkg-shlibdeps adds them (and
# whatever else it finds) to the list above. Such a package is for testing.
if(COAGULUM_SANITIZE OR COAGULUM_FUZZ)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()

include(CPack)
