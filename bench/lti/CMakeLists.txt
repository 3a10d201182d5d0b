add_executable(bench_lti lti_bench.cpp)
target_link_libraries(bench_lti PRIVATE avcosim_lti benchmark::benchmark)
