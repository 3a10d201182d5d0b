# The identification and adaptive-control studies (issue 4): co-simulations of the plant unit with
# the adaptive units, FIR-model loops computed directly, metrics and reports.
add_library(avcosim_adaptive_studies STATIC
  plant_paths.cpp
  study_systems.cpp
  path_identification.cpp
  fir_response.cpp
  identification_study.cpp
  control_cases.cpp
  control_loops.cpp
  control_metrics.cpp
  rls_order_sweep.cpp
  adaptive_study.cpp)
target_link_libraries(avcosim_adaptive_studies PUBLIC avcosim_master avcosim_study_support avcosim_adaptive
                      avcosim_signal avcosim_plant_model avcosim_lti)
target_compile_definitions(avcosim_adaptive_studies PRIVATE
  AVCOSIM_PLANT_RESOURCES="${PROJECT_SOURCE_DIR}/fmu_plant/resources")
