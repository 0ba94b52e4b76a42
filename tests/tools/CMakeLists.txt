# Tests of the post-processing tools (Debian's python3 with numpy).
add_test(NAME tools.flow_number COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_flow_number.py)
set_tests_properties(tools.flow_number PROPERTIES LABELS "tools")
add_test(NAME tools.plot_contacts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_contacts.py)
set_tests_properties(tools.plot_contacts PROPERTIES LABELS "tools")
add_test(NAME tools.plot_displacement COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_displacement.py)
set_tests_properties(tools.plot_displacement PROPERTIES LABELS "tools")
add_test(NAME tools.expected_error COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_expected_error.py)
set_tests_properties(tools.expected_error PROPERTIES LABELS "tools")
