# The robust study's controllers as units: each design is computed at build time by
# avcosim-robust-design and packed as the default resource of its own LtiController-based FMU.

add_executable(avcosim-robust-design design_tool.cpp)
target_link_libraries(avcosim-robust-design PRIVATE avcosim_robust_problem CLI11::CLI11)

set(structure ${PROJECT_SOURCE_DIR}/fmu_plant/resources/robust_study.urdf)
set(design_dir ${CMAKE_CURRENT_BINARY_DIR}/designs)
add_custom_command(OUTPUT ${design_dir}/hinf.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${design_dir}
  COMMAND avcosim-robust-design --structure ${structure} --design hinf --output ${design_dir}/hinf.json
  DEPENDS avcosim-robust-design ${structure}
  COMMENT "Designing the H-infinity controller of the robust study"
  VERBATIM)

add_lti_controller_fmu(HinfController
  GUID "{3f1b7c52-9a64-4e0d-8d2b-6c5e1a7f0b93}"
  DESCRIPTION "Nominal H-infinity controller of the robust study (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE hinf.json
  RESOURCES ${design_dir}/hinf.json)
