# libFuzzer harnesses, linked straight to the library's objects (clang's
# sanitizer runtimes cannot be linked into the shared library).
foreach(h fuzz_ship_ice fuzz_captive fuzz_hostile fuzz_snapshot)
  add_executable(${h} ${h}.c $<TARGET_OBJECTS:ihi_obj>)
  target_include_directories(${h} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
  target_link_libraries(${h} PRIVATE m)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
