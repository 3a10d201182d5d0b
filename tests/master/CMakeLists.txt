# Master tests: pieces without FMUs first, then end to end through the packed FMUs.
add_executable(test_master_base
  time_grid_test.cpp
  step_order_test.cpp
  algebraic_loops_test.cpp
  ssd_test.cpp
  csv_test.cpp
  observers_test.cpp)
target_link_libraries(test_master_base PRIVATE avcosim_master_base GTest::gtest_main)
add_test(NAME master_base COMMAND test_master_base)
target_compile_definitions(test_master_base PRIVATE AVCOSIM_SYSTEMS_DIR="${PROJECT_SOURCE_DIR}/master/systems")

add_executable(test_master_closed_loop_design closed_loop_design_test.cpp)
target_link_libraries(test_master_closed_loop_design PRIVATE avcosim_study_closed_loop GTest::gtest_main)
target_compile_definitions(test_master_closed_loop_design PRIVATE
  AVCOSIM_ROBUST_STRUCTURE="${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf")
add_test(NAME master_closed_loop_design COMMAND test_master_closed_loop_design)

# End to end through the packed units (build them first: the 'fmus' target).
if(TARGET avcosim)
  add_executable(test_master_cli cli_test.cpp command_line.cpp)
  target_link_libraries(test_master_cli PRIVATE avcosim_master_base GTest::gtest_main)
  target_compile_definitions(test_master_cli PRIVATE
    AVCOSIM_EXECUTABLE="$<TARGET_FILE:avcosim>" AVCOSIM_TEST_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(test_master_cli avcosim)
  add_test(NAME master_cli COMMAND test_master_cli)

  add_executable(test_master_closed_loop closed_loop_test.cpp command_line.cpp)
  target_link_libraries(test_master_closed_loop PRIVATE avcosim_studies GTest::gtest_main)
  target_compile_definitions(test_master_closed_loop PRIVATE AVCOSIM_EXECUTABLE="$<TARGET_FILE:avcosim>")
  add_test(NAME master_closed_loop COMMAND test_master_closed_loop)
  set_tests_properties(master_closed_loop PROPERTIES ENVIRONMENT "AVCOSIM_FMU_DIR=${AVCOSIM_FMU_DIR}")

  # Runs through the packed units seen by the in-memory recorder beside the CSV.
  add_executable(test_master_observed_run observed_run_test.cpp command_line.cpp driven_plant.cpp)
  target_link_libraries(test_master_observed_run PRIVATE avcosim_master GTest::gtest_main)
  target_compile_definitions(test_master_observed_run PRIVATE AVCOSIM_EXECUTABLE="$<TARGET_FILE:avcosim>"
    AVCOSIM_TEST_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(test_master_observed_run ThreeCartPlant_fmu DisturbanceSource_fmu)
  add_test(NAME master_observed_run COMMAND test_master_observed_run)

  # The step loop allocates nothing.
  add_executable(test_master_step_loop_allocation step_loop_allocation_test.cpp command_line.cpp driven_plant.cpp)
  target_link_libraries(test_master_step_loop_allocation PRIVATE avcosim_master avcosim_allocation_counter
                        GTest::gtest_main)
  target_compile_definitions(test_master_step_loop_allocation PRIVATE AVCOSIM_EXECUTABLE="$<TARGET_FILE:avcosim>"
    AVCOSIM_TEST_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(test_master_step_loop_allocation ThreeCartPlant_fmu DisturbanceSource_fmu)
  add_test(NAME master_step_loop_allocation COMMAND test_master_step_loop_allocation)

  # The unit settings against the model descriptions the FMUs pack, and through the plant unit.
  add_executable(test_master_unit_settings unit_settings_test.cpp)
  target_link_libraries(test_master_unit_settings PRIVATE avcosim_study_common GTest::gtest_main)
  target_compile_definitions(test_master_unit_settings PRIVATE
    AVCOSIM_MODEL_DESCRIPTIONS="${PROJECT_SOURCE_DIR}/modelDescription" AVCOSIM_TEST_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(test_master_unit_settings ThreeCartPlant_fmu)
  add_test(NAME master_unit_settings COMMAND test_master_unit_settings)
endif()
