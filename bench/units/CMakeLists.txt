# Per-instance cost of every packed unit through its C ABI (instantiate, initialise, first step, free).
if(TARGET avcosim_study_common)
  add_executable(bench_unit_instantiation instantiation_bench.cpp)
  target_link_libraries(bench_unit_instantiation PRIVATE avcosim_study_common benchmark::benchmark)
  add_dependencies(bench_unit_instantiation fmus)
endif()
