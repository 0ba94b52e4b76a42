# Tests of the post-processing tools (Debian's python3 with numpy), test_<name>.py each.
foreach(name asphalt_io flow_number plot_contacts plot_displacement expected_error study_tables plot_force_chains
             output_paths compare_runs side_lift plot_rutting_3d surface_profile load_anchor sensitivity)
  add_test(NAME tools.${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(tools.${name} PROPERTIES LABELS "tools")
endforeach()
# issue 15 (docs/input-checks.md)
set_property(TEST tools.output_paths APPEND PROPERTY LABELS reliability)

# tools/dump2vtk.py and tools/render_paraview.py on a real run of our lmp, read back and
# rendered by Debian's ParaView (pvpython; rendering under an Xvfb: Debian's ParaView
# needs an X server).  Not found: the tests still run, and fail saying what is missing.
if(ASPHALT_DEM_WITH_LAMMPS)
  find_program(PVPYTHON_EXECUTABLE pvpython)
  find_program(XVFB_EXECUTABLE Xvfb)
  if(NOT PVPYTHON_EXECUTABLE)
    set(PVPYTHON_EXECUTABLE pvpython)
  endif()
  if(NOT XVFB_EXECUTABLE)
    set(XVFB_EXECUTABLE Xvfb)
  endif()
  add_test(NAME tools.reproduce_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_quick.sh $<TARGET_FILE:lmp>)
  set_tests_properties(tools.reproduce_quick PROPERTIES LABELS "tools" TIMEOUT 600)
  # issue 20: tools/calibrate.py recovers a synthetic target (two parameters, small sample)
  add_test(NAME tools.calibrate COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate.py
                                        --lmp $<TARGET_FILE:lmp>)
  set_tests_properties(tools.calibrate PROPERTIES LABELS "tools" TIMEOUT 600)
  # issue 20: a run killed after a restart file goes on from it (tools/run_deck.py)
  add_test(NAME tools.run_deck COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_run_deck.py
                                       --lmp $<TARGET_FILE:lmp>)
  set_tests_properties(tools.run_deck PROPERTIES LABELS "tools" TIMEOUT 300)
  foreach(case convert render)
    add_test(NAME tools.dump2vtk.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_dump2vtk.py ${case}
                     --lmp $<TARGET_FILE:lmp> --pvpython ${PVPYTHON_EXECUTABLE} --xvfb ${XVFB_EXECUTABLE})
    set_tests_properties(tools.dump2vtk.${case} PROPERTIES LABELS "tools" TIMEOUT 300)
  endforeach()
endif()

# the Python checks import tools/asphalt_io.py and tests/lammps/lmptest.py
get_property(python_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${python_tests} PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools:${PROJECT_SOURCE_DIR}/tests/lammps")
