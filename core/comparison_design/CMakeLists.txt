# FMI-free design pieces of the final comparison: the H-infinity design for the wide-band plant
# and the sampled loop check. Needs the plant model of fmu_plant, so the comparison study's folder
# adds it (core/CMakeLists.txt is built before fmu_plant).
add_library(avcosim_comparison_design STATIC
  wideband_hinf_design.cpp
  sampled_loop.cpp)
target_include_directories(avcosim_comparison_design PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(avcosim_comparison_design PUBLIC avcosim_lti avcosim_robust avcosim_plant_model)
