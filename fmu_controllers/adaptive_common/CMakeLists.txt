# What the adaptive controller units share: sample-period and enable-time handling, common
# parameter declarations, FIR-file parameters, unit facts, and saving / restoring filter state
# for FMU state.
add_library(avcosim_adaptive_unit_common STATIC
  sampled_unit.cpp
  path_parameter.cpp
  shipped_path_estimates.cpp
  filter_state.cpp)
target_link_libraries(avcosim_adaptive_unit_common PUBLIC avcosim_adaptive avcosim_fmi_layer)

# The default path estimates: the adaptive-study plant's paths identified by NLMS at build time,
# packed into the controller units' resources/ (shipped_path_estimates.hpp names them).
add_library(avcosim_path_identification STATIC sampled_path_identification.cpp)
target_link_libraries(avcosim_path_identification PUBLIC avcosim_lti PRIVATE avcosim_adaptive avcosim_signal)

add_executable(avcosim-path-estimates path_estimate_tool.cpp)
target_link_libraries(avcosim-path-estimates PRIVATE avcosim_path_identification avcosim_plant_model
                      avcosim_adaptive CLI11::CLI11)

set(estimate_dir ${CMAKE_CURRENT_BINARY_DIR}/path_estimates)
set(AVCOSIM_SECONDARY_PATH_800 ${estimate_dir}/secondary_path_800.json CACHE INTERNAL "shipped path estimate")
set(AVCOSIM_SECONDARY_PATH_1600 ${estimate_dir}/secondary_path_1600.json CACHE INTERNAL "shipped path estimate")
set(AVCOSIM_COUPLING_PATH_1600 ${estimate_dir}/coupling_path_1600.json CACHE INTERNAL "shipped path estimate")
set(structure ${AVCOSIM_PLANT_RESOURCE_DIR}/adaptive_study.urdf)
add_custom_command(
  OUTPUT ${AVCOSIM_SECONDARY_PATH_800} ${AVCOSIM_SECONDARY_PATH_1600} ${AVCOSIM_COUPLING_PATH_1600}
  COMMAND avcosim-path-estimates --structure ${structure} --output-dir ${estimate_dir}
  DEPENDS avcosim-path-estimates ${structure}
  COMMENT "Identifying the adaptive-study plant's paths by NLMS (default path estimates of the adaptive units)"
  VERBATIM)
# The units share that one run: a target of its own makes it run once, not once per unit.
add_custom_target(adaptive_path_estimates
  DEPENDS ${AVCOSIM_SECONDARY_PATH_800} ${AVCOSIM_SECONDARY_PATH_1600} ${AVCOSIM_COUPLING_PATH_1600})
