# FMI-free design pieces of the final comparison: the H-infinity design for the wide-band plant
# and the sampled loop check.
add_library(avcosim_comparison_design STATIC
  wideband_hinf_design.cpp
  sampled_loop.cpp)
target_link_libraries(avcosim_comparison_design PUBLIC avcosim_lti avcosim_robust avcosim_plant_model)
