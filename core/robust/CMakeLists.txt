# Robust-control numerics on top of SLICOT, DSDP and LAPACK (SLICOT and DSDP are called from here only).
add_library(avcosim_robust STATIC
  slicot.cpp
  stability.cpp
  state_balancing.cpp
  frequency_response.cpp
  peak_gain.cpp
  central_controller.cpp
  hinf_synthesis.cpp
  block_structure.cpp
  mu_upper_bound.cpp
  full_scaling_bound.cpp
  mu_lower_bound.cpp
  parallel_for.cpp
  mu_analysis.cpp
  mu_peak.cpp
  uncertain_system.cpp
  robust_margins.cpp
  perturbation_realization.cpp
  worst_case.cpp
  magnitude_fit.cpp
  dg_scaling_fit.cpp
  g_scaling_transform.cpp
  full_d_scaling_fit.cpp
  soft_max_minimizer.cpp
  dk_iteration.cpp
  model_reduction.cpp
  numerical_libraries.cpp
)
target_link_libraries(avcosim_robust PUBLIC avcosim_lti Eigen3::Eigen PRIVATE avcosim_slicot avcosim_dsdp Threads::Threads ${CMAKE_DL_LIBS})
