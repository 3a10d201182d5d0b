# Adaptive filters of the adaptive study (NLMS, FxLMS and its transform-domain modified form,
# feedback FxLMS, RLS), free of FMI.
add_library(avcosim_adaptive STATIC
  tapped_delay_line.cpp
  divergence_guard.cpp
  fir_filter.cpp
  fir_file.cpp
  path_contribution.cpp
  filtered_reference.cpp
  nlms.cpp
  fxlms.cpp
  feedback_fxlms.cpp
  sliding_dft.cpp
  transform_domain_fxlms.cpp
  rls.cpp
  fast_rls.cpp
  rls_feedforward.cpp
  misalignment.cpp)
target_link_libraries(avcosim_adaptive PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
