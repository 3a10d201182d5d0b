add_executable(signal_tests
  multisine_test.cpp
  number_list_test.cpp
  metrics_test.cpp
  welch_psd_test.cpp
  noise_test.cpp)
target_link_libraries(signal_tests PRIVATE avcosim_signal GTest::gtest_main)
add_test(NAME signal_tests COMMAND signal_tests)
