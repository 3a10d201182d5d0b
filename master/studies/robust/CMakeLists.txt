# The robust study (`avcosim study robust`): designs, mu analyses, worst case and co-simulation.
add_library(avcosim_study_robust STATIC
  controller_robustness.cpp
  plant_realisation.cpp
  robust_loop_system.cpp
  bode_comparison.cpp
  robust_study.cpp)
target_include_directories(avcosim_study_robust PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avcosim_study_robust PUBLIC avcosim_master avcosim_study_support avcosim_robust_problem)
target_compile_definitions(avcosim_study_robust PRIVATE
  AVCOSIM_PLANT_RESOURCES="${PROJECT_SOURCE_DIR}/fmu_plant/resources")
