# What the studies share: the report writer and plots, where the build's units and designs are,
# the unit settings, the recorded runs, the pieces of their systems, series windows, and the
# adaptive-study plant's paths, identification, control cases and FIR responses.
add_library(avcosim_study_common STATIC
  fmu_locator.cpp
  gnuplot_plot.cpp
  study_report.cpp
  unit_settings.cpp
  recorded_run.cpp
  series_window.cpp
  plant_controller_loop.cpp
  study_systems.cpp
  plant_paths.cpp
  path_identification.cpp
  control_cases.cpp
  fir_response.cpp)
target_link_libraries(avcosim_study_common PUBLIC avcosim_master avcosim_adaptive avcosim_signal avcosim_plant_model
                      avcosim_lti nlohmann_json::nlohmann_json)
target_compile_definitions(avcosim_study_common PRIVATE AVCOSIM_BUILD_FMU_DIR="${AVCOSIM_FMU_DIR}"
  AVCOSIM_BUILD_ROBUST_DESIGN_DIR="${PROJECT_BINARY_DIR}/fmu_controllers/robust_controllers/designs"
  AVCOSIM_PLANT_RESOURCES="${AVCOSIM_PLANT_RESOURCE_DIR}")
