if(TARGET avcosim_studies)
  # The master's step loop timed against the same units called directly (shared by the
  # closed-loop and the adaptive-loop benchmarks).
  add_library(avcosim_step_loop_timing STATIC step_loop_timing.cpp)
  target_link_libraries(avcosim_step_loop_timing PUBLIC avcosim_master)
  add_executable(bench_master closed_loop_bench.cpp)
  target_link_libraries(bench_master PRIVATE avcosim_step_loop_timing avcosim_studies avcosim_signal
                        benchmark::benchmark)
endif()
