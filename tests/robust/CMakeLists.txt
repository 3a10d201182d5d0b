# One executable per area of core/robust.
foreach(area parallel_for peak_gain hinf_synthesis mu_bounds full_scaling_bound mu_analysis mu_peak uncertain_system model_reduction magnitude_fit dg_scaling_fit g_scaling_transform full_d_scaling_fit worst_case dk_iteration)
  add_executable(robust_${area}_test ${area}_test.cpp)
  target_link_libraries(robust_${area}_test PRIVATE avcosim_robust GTest::gtest_main)
  add_test(NAME robust.${area} COMMAND robust_${area}_test)
endforeach()
