# The robust study's design problem, designs and their units.
add_executable(robust_problem_test generalized_plant_test.cpp hinf_design_test.cpp)
target_link_libraries(robust_problem_test PRIVATE avcosim_robust_problem GTest::gtest_main)
target_compile_definitions(robust_problem_test PRIVATE
  ROBUST_STUDY_URDF="${PROJECT_SOURCE_DIR}/fmu_plant/resources/robust_study.urdf")
add_test(NAME robust_study.problem COMMAND robust_problem_test)
