# Configure-time checks: a LAMMPS of the wrong version stops the configure with a
# message that says what to do.
add_test(NAME cmake.wrong_lammps_version
         COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/wrong-version
                 -DLAMMPS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fake-lammps)
set_tests_properties(cmake.wrong_lammps_version PROPERTIES
  PASS_REGULAR_EXPRESSION "Found LAMMPS 20230802.*expects[ \n]+Debian[ \n]+12's[ \n]+LAMMPS[ \n]+20210929[ \n]+\\(apt-get[ \n]+install[ \n]+liblammps-dev\\)"
  LABELS "error")
