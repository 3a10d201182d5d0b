# The structure model library (URDF loading, Annex A models, dynamics).
add_executable(plant_model_tests structure_loader_test.cpp linear_models_test.cpp plant_dynamics_test.cpp)
target_link_libraries(plant_model_tests PRIVATE avcosim_plant_model GTest::gtest_main)
target_compile_definitions(plant_model_tests PRIVATE
  AVCOSIM_PLANT_RESOURCE_DIR="${AVCOSIM_PLANT_RESOURCE_DIR}")
add_test(NAME plant_model_tests COMMAND plant_model_tests)

# The ThreeCartPlant's steppers and delay, and both unit classes driven directly.
add_executable(plant_unit_tests steppers_test.cpp input_delay_test.cpp three_cart_plant_test.cpp
               disturbance_source_test.cpp)
target_link_libraries(plant_unit_tests PRIVATE avcosim_three_cart_plant avcosim_disturbance_source GTest::gtest_main)
target_compile_definitions(plant_unit_tests PRIVATE
  AVCOSIM_PLANT_RESOURCE_DIR="${AVCOSIM_PLANT_RESOURCE_DIR}")
add_test(NAME plant_unit_tests COMMAND plant_unit_tests)

# Both units through the packed FMUs and their C ABI (needs the importer).
if(TARGET avcosim_importer)
  add_executable(plant_fmu_tests packed_fmu_test.cpp)
  target_link_libraries(plant_fmu_tests PRIVATE avcosim_importer avcosim_plant_model GTest::gtest_main)
  add_dependencies(plant_fmu_tests ThreeCartPlant_fmu DisturbanceSource_fmu)
  target_compile_definitions(plant_fmu_tests PRIVATE
    AVCOSIM_PLANT_RESOURCE_DIR="${AVCOSIM_PLANT_RESOURCE_DIR}"
    AVCOSIM_PLANT_FMU="${AVCOSIM_FMU_DIR}/ThreeCartPlant.fmu"
    AVCOSIM_SOURCE_FMU="${AVCOSIM_FMU_DIR}/DisturbanceSource.fmu")
  add_test(NAME plant_fmu_tests COMMAND plant_fmu_tests)
endif()

# doStep allocates nothing: malloc of the statically linked code is wrapped to count.
add_executable(plant_allocation_tests allocation_test.cpp)
target_link_libraries(plant_allocation_tests PRIVATE avcosim_three_cart_plant avcosim_disturbance_source
                      avcosim_allocation_counter GTest::gtest_main)
target_compile_definitions(plant_allocation_tests PRIVATE
  AVCOSIM_PLANT_RESOURCE_DIR="${AVCOSIM_PLANT_RESOURCE_DIR}")
add_test(NAME plant_allocation_tests COMMAND plant_allocation_tests)
