add_executable(test_lti
  state_space_json_test.cpp interconnect_test.cpp sum_block_test.cpp discretize_test.cpp
  frequency_response_test.cpp riccati_test.cpp lqg_test.cpp held_input_stepper_test.cpp annex_a_plant_test.cpp)
target_link_libraries(test_lti PRIVATE avcosim_lti GTest::gtest_main)
add_test(NAME lti COMMAND test_lti)
