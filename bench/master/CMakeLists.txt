if(TARGET avcosim_studies)
  add_executable(bench_master closed_loop_bench.cpp)
  target_link_libraries(bench_master PRIVATE avcosim_studies avcosim_signal benchmark::benchmark)
endif()
