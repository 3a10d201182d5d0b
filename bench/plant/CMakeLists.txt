add_executable(plant_bench plant_step_bench.cpp)
target_link_libraries(plant_bench PRIVATE avcosim_three_cart_plant benchmark::benchmark)
target_compile_definitions(plant_bench PRIVATE AVCOSIM_PLANT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/fmu_plant/resources")
target_compile_options(plant_bench PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-missing-field-initializers>)
