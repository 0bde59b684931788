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
