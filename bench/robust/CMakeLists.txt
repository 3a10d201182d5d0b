add_executable(robust_bench robust_bench.cpp)
target_link_libraries(robust_bench PRIVATE avcosim_robust avcosim_lti benchmark::benchmark)
