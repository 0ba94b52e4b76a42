# Unit tests of the LAMMPS-free VEPD core (issue 3) and rig parts (issue 14).
add_executable(vepd_unit_tests
  test_params.cpp
  test_param_file.cpp
  test_viscoelastic.cpp
  test_elastoplastic.cpp
  test_ep_return.cpp
  test_linear.cpp
  test_contact.cpp
  test_contact_break.cpp
  test_bond_list.cpp
  test_rig.cpp
  test_geometry3d.cpp
  test_timestep.cpp
  test_sweep.cpp)
target_link_libraries(vepd_unit_tests PRIVATE vepd_core rig_core Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(vepd_unit_tests PRIVATE PARAM_FILES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/param_files" POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
include(GoogleTest)
gtest_discover_tests(vepd_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# issue 15 "Nothing silent" (docs/input-checks.md): ctest -L reliability (one label only:
# gtest_discover_tests splits a list of labels)
add_executable(vepd_reliability_tests test_reliability.cpp)
target_link_libraries(vepd_reliability_tests PRIVATE vepd_core rig_core GTest::gtest_main)
target_compile_definitions(vepd_reliability_tests PRIVATE POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
gtest_discover_tests(vepd_reliability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reliability)
