# Third-party packages, all from Debian (tools/setup.sh installs them).
find_package(Eigen3 3.3 NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen 3 not found: install it with `apt-get install libeigen3-dev` "
                      "(or run tools/setup.sh, which installs everything the build needs).")
endif()
find_package(GTest)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "GoogleTest not found: install it with `apt-get install libgtest-dev` "
                      "(or run tools/setup.sh).")
endif()
include(GoogleTest)
find_package(benchmark QUIET)

# The deck tests check LAMMPS output with small Python scripts (standard library
# only).  Prefer Debian's interpreter: that is where python3-numpy/matplotlib live.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.7 COMPONENTS Interpreter)
