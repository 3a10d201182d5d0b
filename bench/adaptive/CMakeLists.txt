add_executable(adaptive_bench adaptive_bench.cpp)
target_link_libraries(adaptive_bench PRIVATE avcosim_adaptive benchmark::benchmark benchmark::benchmark_main)
add_executable(fast_rls_long_run_bench fast_rls_long_run_bench.cpp)
target_link_libraries(fast_rls_long_run_bench PRIVATE avcosim_adaptive benchmark::benchmark
                      benchmark::benchmark_main)
# The whole loop through the master and the packed units, against the units called directly.
if(TARGET avcosim_study_adaptive)
  add_library(avcosim_true_path_file STATIC true_path_file.cpp)
  target_link_libraries(avcosim_true_path_file PUBLIC avcosim_study_common avcosim_adaptive)
  add_executable(adaptive_loop_bench adaptive_loop_bench.cpp)
  target_link_libraries(adaptive_loop_bench PRIVATE avcosim_study_adaptive avcosim_step_loop_timing
                        avcosim_true_path_file)
  # Long runs: resident memory through 10^7 steps of each controller's loop.
  add_executable(soak_bench soak_bench.cpp)
  target_link_libraries(soak_bench PRIVATE avcosim_study_adaptive avcosim_true_path_file)
  foreach(bench adaptive_loop_bench soak_bench)
    add_dependencies(${bench} ThreeCartPlant_fmu DisturbanceSource_fmu FxlmsController_fmu
                     FeedbackFxlmsController_fmu RlsFeedforwardController_fmu)
  endforeach()
endif()
