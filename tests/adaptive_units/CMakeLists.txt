# The adaptive units through their packed FMUs and the importer, against the core filters; their
# shipped path estimates against the plant model.
if(TARGET avcosim_importer AND TARGET FxlmsController_fmu AND TARGET RlsFeedforwardController_fmu)
  add_executable(test_adaptive_units unit_harness.cpp controller_units_test.cpp nlms_identifier_test.cpp
                 unit_errors_test.cpp shipped_estimates_test.cpp default_controllers_test.cpp
                 whole_period_steps_test.cpp)
  target_link_libraries(test_adaptive_units PRIVATE avcosim_importer avcosim_adaptive avcosim_plant_model
                        GTest::gtest_main)
  target_compile_definitions(test_adaptive_units PRIVATE AVCOSIM_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(test_adaptive_units NlmsIdentifier_fmu FxlmsController_fmu FeedbackFxlmsController_fmu
                   RlsFeedforwardController_fmu ThreeCartPlant_fmu)
  add_test(NAME adaptive_units COMMAND test_adaptive_units)
endif()
