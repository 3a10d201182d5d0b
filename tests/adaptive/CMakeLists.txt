# Adaptive filters: one executable per area, each a CTest test.
foreach(area fir identification rls_numerics fast_rls control divergence transform_domain)
  add_executable(adaptive_${area}_test ${area}_test.cpp)
  target_link_libraries(adaptive_${area}_test PRIVATE avcosim_adaptive GTest::gtest_main)
  add_test(NAME adaptive_${area} COMMAND adaptive_${area}_test)
endforeach()
