add_executable(adaptive_bench adaptive_bench.cpp)
target_link_libraries(adaptive_bench PRIVATE avcosim_adaptive benchmark::benchmark benchmark::benchmark_main)
add_executable(fast_rls_long_run_bench fast_rls_long_run_bench.cpp)
target_link_libraries(fast_rls_long_run_bench PRIVATE avcosim_adaptive benchmark::benchmark
                      benchmark::benchmark_main)
# The whole loop through the master and the packed units, against the units called directly.
if(TARGET avcosim_study_adaptive)
  add_executable(adaptive_loop_bench adaptive_loop_bench.cpp)
  target_link_libraries(adaptive_loop_bench PRIVATE avcosim_study_adaptive avcosim_step_loop_timing)
  add_dependencies(adaptive_loop_bench ThreeCartPlant_fmu DisturbanceSource_fmu FxlmsController_fmu
                   FeedbackFxlmsController_fmu RlsFeedforwardController_fmu)
endif()
