# The robust study's design problem, designs and their units.
add_executable(robust_problem_test generalized_plant_test.cpp study_weights_test.cpp hinf_design_test.cpp
                                   design_record_test.cpp)
target_link_libraries(robust_problem_test PRIVATE avcosim_robust_problem GTest::gtest_main)
target_compile_definitions(robust_problem_test PRIVATE
  ROBUST_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf")
add_test(NAME robust_study.problem COMMAND robust_problem_test)

# The designs on 1 and 2 threads, twice: bit-identical.
add_executable(robust_reproducible_test reproducible_design_test.cpp)
target_link_libraries(robust_reproducible_test PRIVATE avcosim_robust_problem GTest::gtest_main)
target_compile_definitions(robust_reproducible_test PRIVATE
  ROBUST_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf")
add_test(NAME robust_study.reproducible COMMAND robust_reproducible_test)
# A thread count that is not a positive integer is refused before any design starts.
add_test(NAME robust_study.threads_variable_refused
  COMMAND avcosim-robust-design --structure ${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf
          --output-dir ${CMAKE_CURRENT_BINARY_DIR}/refused_designs)
set_tests_properties(robust_study.threads_variable_refused PROPERTIES ENVIRONMENT AVCOSIM_THREADS=two
  PASS_REGULAR_EXPRESSION "AVCOSIM_THREADS=\"two\": the number of threads must be a positive integer")

# The sampled plants are closed with the H-infinity design and with the packed mu designs.
add_executable(robust_sampling_test sampled_robustness_test.cpp dk_design_test.cpp full_scaling_peak_test.cpp
                                    mu_peak_design_test.cpp)
target_link_libraries(robust_sampling_test PRIVATE avcosim_robust_problem GTest::gtest_main)
target_compile_definitions(robust_sampling_test PRIVATE
  ROBUST_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf"
  ROBUST_DESIGNS_DIR="${PROJECT_BINARY_DIR}/fmu_controllers/robust_controllers/designs")
add_dependencies(robust_sampling_test robust_designs)
add_test(NAME robust_study.sampling COMMAND robust_sampling_test)

# The designed controller unit against the plant unit, through the master.
if(TARGET avcosim_study_robust AND TARGET MixedMuReducedController_fmu)
  add_executable(robust_corners_test corners_cosimulation_test.cpp)
  target_link_libraries(robust_corners_test PRIVATE avcosim_study_robust GTest::gtest_main)
  target_compile_definitions(robust_corners_test PRIVATE
    ROBUST_STUDY_URDF="${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf"
    ROBUST_DESIGNS_DIR="${PROJECT_BINARY_DIR}/fmu_controllers/robust_controllers/designs")
  add_dependencies(robust_corners_test HinfController_fmu MuController_fmu MixedMuController_fmu
                   MixedMuReducedController_fmu MuForceTermsController_fmu MixedMuForceTermsController_fmu
                   MixedMuForceTermsReducedController_fmu ThreeCartPlant_fmu DisturbanceSource_fmu)
  add_test(NAME robust_study.corners COMMAND robust_corners_test)
endif()
