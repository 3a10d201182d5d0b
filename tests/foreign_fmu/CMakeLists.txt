# FMUs made the way other exporters make them (plain C from the standard's text, hand-written
# model descriptions, no export layer), run by the importer and the avcosim command.
set(foreign_fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/fmus)
foreach(model Dahlquist Stair Faulty)
  string(TOLOWER ${model} source)
  add_library(${model} MODULE units/foreign_fmi2.c units/${source}.c)
  target_link_libraries(${model} PRIVATE avcosim_fmi_abi m)
  set_target_properties(${model} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/binaries)
  avcosim_pack_fmu(${model} LIBRARY ${model} MODEL_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/units/${model}.xml
                   DIRECTORY ${foreign_fmu_dir})
endforeach()

add_executable(test_foreign_importer importer_test.cpp)
target_link_libraries(test_foreign_importer PRIVATE avcosim_importer GTest::gtest_main)
add_dependencies(test_foreign_importer Dahlquist_fmu Stair_fmu)
target_compile_definitions(test_foreign_importer PRIVATE AVCOSIM_FOREIGN_FMU_DIR="${foreign_fmu_dir}")
add_test(NAME foreign_fmu_importer COMMAND test_foreign_importer)

if(TARGET avcosim)
  # fault_test.cpp: the master under a unit's faults (Faulty returns fmi2Discard, fmi2Error or
  # fmi2Fatal, crashes or hangs in fmi2DoStep, on request).
  add_executable(test_foreign_cli cli_test.cpp fault_test.cpp ${PROJECT_SOURCE_DIR}/tests/master/command_line.cpp)
  target_link_libraries(test_foreign_cli PRIVATE avcosim_master_base GTest::gtest_main)
  add_dependencies(test_foreign_cli avcosim Dahlquist_fmu Stair_fmu Faulty_fmu)
  target_compile_definitions(test_foreign_cli PRIVATE
    AVCOSIM_EXECUTABLE="$<TARGET_FILE:avcosim>" AVCOSIM_FOREIGN_FMU_DIR="${foreign_fmu_dir}"
    AVCOSIM_TEST_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_test(NAME foreign_fmu_cli COMMAND test_foreign_cli)
endif()

