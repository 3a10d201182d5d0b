# The study's design problem lives in core/robust_problem; core/CMakeLists.txt does not list it
# (it needs the plant model of fmu_plant), so it is added here, before the designs that use it.
if(NOT TARGET avcosim_robust_problem)
  add_subdirectory(${PROJECT_SOURCE_DIR}/core/robust_problem ${CMAKE_BINARY_DIR}/core/robust_problem)
endif()
