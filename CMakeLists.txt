# asphalt-dem: DEM of asphalt concrete with a cohesive viscoelastic-elastoplastic-
# damage (VEPD) contact law, as LAMMPS styles.  See README.md.
cmake_minimum_required(VERSION 3.16)
project(asphalt_dem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the styles also go into a plugin .so
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(ASPHALT_DEM_WITH_LAMMPS "Build the LAMMPS styles, lmp and the plugin (OFF: contact-law core only)" ON)
# OFF in the second configuration that tools/setup.sh --lammps-2025 makes against another
# LAMMPS: the tests that do not depend on LAMMPS (unit, tools, bench, configure checks
# against Debian's LAMMPS) run once, in the first.
option(ASPHALT_DEM_CORE_TESTS "Also build and register the tests that do not depend on the LAMMPS version" ON)

include(Dependencies)   # Eigen, GoogleTest, Google Benchmark, Python for the deck checks

enable_testing()

# The contact law: plain C++, no LAMMPS.
add_subdirectory(src/vepd)
add_subdirectory(src/rig)
if(ASPHALT_DEM_CORE_TESTS)
  add_subdirectory(tests/unit)
  add_subdirectory(tests/tools)
  add_subdirectory(bench)
endif()

# The LAMMPS adapters: styles, our lmp, the plugin, and the deck tests.
if(ASPHALT_DEM_WITH_LAMMPS)
  include(LammpsHeaders)  # Debian's LAMMPS + the matching full source headers
  add_subdirectory(src/lammps)
  add_subdirectory(tests/lammps)
  add_subdirectory(tests/docs)    # the command pages: every example runs
  if(ASPHALT_DEM_CORE_TESTS)
    add_subdirectory(tests/cmake)
  endif()
endif()

# cmake --install: the decks, parameter files, tools and docs under share/asphalt-dem
# (examples/<scene>/in.* find ../../potentials and ../../tools there as in the clone),
# and BUILD_INFO, the commit the tools' run manifests name when there is no git checkout.
include(GNUInstallDirs)
set(ASPHALT_DEM_DATADIR ${CMAKE_INSTALL_DATADIR}/asphalt-dem)
install(DIRECTORY examples potentials docs DESTINATION ${ASPHALT_DEM_DATADIR}
        PATTERN "out" EXCLUDE PATTERN "*.restart*" EXCLUDE PATTERN "log.lammps" EXCLUDE)
install(DIRECTORY tools DESTINATION ${ASPHALT_DEM_DATADIR} USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE PATTERN "setup.sh" EXCLUDE PATTERN "run-tests.sh" EXCLUDE
        PATTERN "run-main.sh" EXCLUDE)   # these build the clone
install(FILES README.md LICENSE CITATION.cff DESTINATION ${ASPHALT_DEM_DATADIR})
install(CODE "
  execute_process(COMMAND git -C \"${CMAKE_CURRENT_SOURCE_DIR}\" rev-parse HEAD
                  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND git -C \"${CMAKE_CURRENT_SOURCE_DIR}\" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE _dirty ERROR_QUIET)
  if(_dirty)
    set(_dirty 1)
  else()
    set(_dirty 0)
  endif()
  if(NOT _commit)
    set(_commit unknown)
  endif()
  file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${ASPHALT_DEM_DATADIR}/BUILD_INFO\"
       \"version=${PROJECT_VERSION}\\ncommit=\${_commit}\\ndirty=\${_dirty}\\nlammps=${ASPHALT_LAMMPS_VERSION}\\n\")
")
