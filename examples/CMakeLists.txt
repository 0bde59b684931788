# Thin example programs: public header only. Each is also run as a test.
function(ihi_example name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE ihi::ihi m)
endfunction()

ihi_example(hull_info)
if(IHI_BUILD_TESTS)
  add_test(NAME example_hull_info COMMAND hull_info ${CMAKE_CURRENT_BINARY_DIR}/hull_info_waterline.csv)
  set_tests_properties(example_hull_info PROPERTIES PASS_REGULAR_EXPRESSION "\"node_count\":[1-9]")
endif()

ihi_example(kvlcc2_manoeuvres)
if(IHI_BUILD_TESTS)
  add_test(NAME example_kvlcc2_manoeuvres COMMAND kvlcc2_manoeuvres)
  set_tests_properties(example_kvlcc2_manoeuvres PROPERTIES PASS_REGULAR_EXPRESSION "\"zz20_overshoot2_deg\":[0-9]")
endif()

ihi_example(free_run_zigzag)
if(IHI_BUILD_TESTS)
  add_test(NAME example_free_run_zigzag COMMAND free_run_zigzag ${CMAKE_CURRENT_BINARY_DIR}/free_run_zigzag.csv)
  set_tests_properties(example_free_run_zigzag PROPERTIES PASS_REGULAR_EXPRESSION "\"overshoot1_deg\":[0-9]")
endif()

ihi_example(holtrop_table)
if(IHI_BUILD_TESTS)
  add_test(NAME example_holtrop_table COMMAND holtrop_table)
  set_tests_properties(example_holtrop_table PROPERTIES PASS_REGULAR_EXPRESSION "\"total_1984\":[0-9]")
endif()
