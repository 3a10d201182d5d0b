# The structure model library (URDF loading, Annex A models, dynamics).
add_executable(plant_model_tests structure_loader_test.cpp linear_models_test.cpp plant_dynamics_test.cpp)
target_link_libraries(plant_model_tests PRIVATE avcosim_plant_model GTest::gtest_main)
target_compile_definitions(plant_model_tests PRIVATE
  AVCOSIM_PLANT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/fmu_plant/resources")
add_test(NAME plant_model_tests COMMAND plant_model_tests)
