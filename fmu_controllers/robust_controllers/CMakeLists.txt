# The robust study's controllers as units: each design is computed at build time by
# avcosim-robust-design and packed as the default resource of its own LtiController-based FMU.

add_executable(avcosim-robust-design design_tool.cpp)
target_link_libraries(avcosim-robust-design PRIVATE avcosim_robust_problem CLI11::CLI11)

set(structure ${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf)
set(design_dir ${CMAKE_CURRENT_BINARY_DIR}/designs)
# One run gives the seven designs and their record (designs.json and design_run.json, its threads
# and times, which the robust study reads):
# H-infinity; on Annex A's model and on the accelerations with their force terms, a complex DK
# design, a mixed-mu design (D-G-K on Annex A's model, DK weighted towards mixed mu with the force
# terms), and a truncation of the latter.
set(design_files hinf mu_complex mu_mixed reduced mu_force_terms mu_mixed_force_terms reduced_force_terms designs design_run)
list(TRANSFORM design_files APPEND .json)
list(TRANSFORM design_files PREPEND ${design_dir}/ OUTPUT_VARIABLE designs)
# AVCOSIM_ROBUST_DESIGNS_FROM names the design folder of another build of the same commit (a
# sanitizer or coverage build, say): its designs are copied instead of designed again.
set(AVCOSIM_ROBUST_DESIGNS_FROM "" CACHE PATH
    "Copy the robust designs from this folder of another build instead of designing them")
if(AVCOSIM_ROBUST_DESIGNS_FROM)
  list(TRANSFORM design_files PREPEND ${AVCOSIM_ROBUST_DESIGNS_FROM}/ OUTPUT_VARIABLE reused)
  add_custom_command(OUTPUT ${designs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${design_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${reused} ${design_dir}
    DEPENDS ${reused}
    COMMENT "Copying the robust designs from ${AVCOSIM_ROBUST_DESIGNS_FROM}"
    VERBATIM)
else()
  add_custom_command(OUTPUT ${designs}
    COMMAND avcosim-robust-design --structure ${structure} --output-dir ${design_dir}
    DEPENDS avcosim-robust-design ${structure}
    COMMENT "Designing the controllers of the robust study (H-infinity, DK iterations, order reduction)"
    VERBATIM)
endif()
# The units share that one run: a target of their own makes it run once, not once per unit.
add_custom_target(robust_designs DEPENDS ${designs})

add_lti_controller_fmu(HinfController
  GUID "{3f1b7c52-9a64-4e0d-8d2b-6c5e1a7f0b93}"
  DESCRIPTION "Nominal H-infinity controller of the robust study (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE hinf.json
  RESOURCES ${design_dir}/hinf.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MuController
  GUID "{b7d2e0a4-5c31-4f8e-9a6b-2e4c8d1f7a05}"
  DESCRIPTION "Complex mu controller of the robust study by DK iteration with full D on the repeated k and b (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE mu_complex.json
  RESOURCES ${design_dir}/mu_complex.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MixedMuController
  GUID "{4e9a1c6d-0b83-47f2-a5d9-8c3f6e2b1d70}"
  DESCRIPTION "Mixed mu controller of the robust study by D-G-K iteration (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE mu_mixed.json
  RESOURCES ${design_dir}/mu_mixed.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MixedMuReducedController
  GUID "{d05f3b82-7e1a-4c69-b4e0-1a9d5c7f3e28}"
  DESCRIPTION "Balanced truncation of the mixed mu controller of the robust study (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE reduced.json
  RESOURCES ${design_dir}/reduced.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MuForceTermsController
  GUID "{6a2c9e14-3b7f-4d05-8e91-c4f0a27d5b36}"
  DESCRIPTION "Complex mu controller of the robust study by DK iteration on accelerations with their force terms, as the plant unit measures them (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE mu_force_terms.json
  RESOURCES ${design_dir}/mu_force_terms.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MixedMuForceTermsController
  GUID "{9c3e5a71-2d48-4b96-a0f3-7e1b6d8c2f54}"
  DESCRIPTION "Mixed mu controller of the robust study by DK iteration weighted towards mixed mu, on accelerations with their force terms, as the plant unit measures them (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE mu_mixed_force_terms.json
  RESOURCES ${design_dir}/mu_mixed_force_terms.json
  RESOURCE_DEPENDS robust_designs)
add_lti_controller_fmu(MixedMuForceTermsReducedController
  GUID "{e2a7c04b-6f19-4d3e-8b52-0c9d4f6a1e87}"
  DESCRIPTION "Smallest balanced truncation of the force-terms mixed mu controller of the robust study that keeps robust performance (am2, am3 -> u), exact over each communication step"
  CONTROLLER_FILE reduced_force_terms.json
  RESOURCES ${design_dir}/reduced_force_terms.json
  RESOURCE_DEPENDS robust_designs)
