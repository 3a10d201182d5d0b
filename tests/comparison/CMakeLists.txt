# The final comparison: the wide-band H-infinity design (no FMU), then short co-simulated runs of
# both controllers through the packed units (build the 'fmus' target first).
add_executable(comparison_design_test wideband_hinf_design_test.cpp)
target_link_libraries(comparison_design_test PRIVATE avcosim_comparison_design GTest::gtest_main)
target_compile_definitions(comparison_design_test PRIVATE
  ADAPTIVE_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/adaptive_study.urdf")
add_test(NAME comparison.design COMMAND comparison_design_test)

if(TARGET avcosim_study_comparison)
  add_executable(comparison_short_runs_test short_runs_test.cpp)
  target_link_libraries(comparison_short_runs_test PRIVATE avcosim_study_comparison GTest::gtest_main)
  target_compile_definitions(comparison_short_runs_test PRIVATE
    ADAPTIVE_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/adaptive_study.urdf")
  add_test(NAME comparison.short_runs COMMAND comparison_short_runs_test)
  set_tests_properties(comparison.short_runs PROPERTIES ENVIRONMENT "AVCOSIM_FMU_DIR=${AVCOSIM_FMU_DIR}")
endif()

