# The FMI 2.0 co-simulation FMU (docs/fmu.md): binaries/linux64/ihi_ship.so, linked with
# libihi's objects and exporting only the fmi2 functions, and modelDescription.xml generated
# from the same table of variables, zipped into ihi_ship.fmu.
find_program(IHI_ZIP zip)
if(NOT IHI_ZIP)
  message(STATUS "FMU not built: no zip program (Debian: zip)")
  return()
endif()

add_library(ihi_ship_fmu MODULE fmu.c $<TARGET_OBJECTS:ihi_obj>)
target_include_directories(ihi_ship_fmu PRIVATE ${PROJECT_SOURCE_DIR}/include
                           ${PROJECT_BINARY_DIR}/include)
set_target_properties(ihi_ship_fmu PROPERTIES OUTPUT_NAME ihi_ship PREFIX ""
                      C_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
# the fmi2 functions are the standard's entry points, declared by no header of ours
target_compile_options(ihi_ship_fmu PRIVATE -Wno-missing-prototypes)
target_link_libraries(ihi_ship_fmu PRIVATE m)
target_link_options(ihi_ship_fmu PRIVATE
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2.map -Wl,--no-undefined)

add_executable(gen_model_description gen_model_description.c)

set(IHI_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/fmu)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ihi_ship.fmu
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${IHI_FMU_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IHI_FMU_DIR}/binaries/linux64
  COMMAND gen_model_description ${IHI_FMU_DIR}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:ihi_ship_fmu>
          ${IHI_FMU_DIR}/binaries/linux64/ihi_ship.so
  COMMAND ${CMAKE_COMMAND} -E rm -f ${CMAKE_CURRENT_BINARY_DIR}/ihi_ship.fmu
  COMMAND ${CMAKE_COMMAND} -E chdir ${IHI_FMU_DIR}
          ${IHI_ZIP} -q -X -r ${CMAKE_CURRENT_BINARY_DIR}/ihi_ship.fmu modelDescription.xml binaries
  DEPENDS ihi_ship_fmu gen_model_description
  COMMENT "Packing ihi_ship.fmu")
add_custom_target(fmu ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/ihi_ship.fmu)

# A third-party master's view of the FMU: tests/fmi2/test_fmu.py loads the .fmu and compares a
# zig-zag in ice with the same run through the C API (tests/fmi2/zigzag_capi.c).
if(IHI_BUILD_TESTS AND IHI_SYSTEM_PYTHON)
  add_executable(zigzag_capi ${PROJECT_SOURCE_DIR}/tests/fmi2/zigzag_capi.c)
  target_link_libraries(zigzag_capi PRIVATE ihi::ihi m)
  add_test(NAME fmu_master
           COMMAND ${IHI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tests/fmi2/test_fmu.py
                   ${CMAKE_CURRENT_BINARY_DIR}/ihi_ship.fmu $<TARGET_FILE:zigzag_capi>)
endif()
