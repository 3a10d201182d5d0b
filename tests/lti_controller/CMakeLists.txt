# The LtiController unit through its packed FMU and the importer.
if(TARGET avcosim_importer AND TARGET LtiController_fmu)
  add_executable(test_lti_controller lti_controller_test.cpp)
  target_link_libraries(test_lti_controller PRIVATE avcosim_importer avcosim_lti GTest::gtest_main)
  target_compile_definitions(test_lti_controller PRIVATE LTI_CONTROLLER_FMU="${AVCOSIM_FMU_DIR}/LtiController.fmu")
  add_dependencies(test_lti_controller LtiController_fmu)
  add_test(NAME lti_controller COMMAND test_lti_controller)
endif()
