# Comparing the metrics.json of two runs of the studies (scripts/compare-study-metrics.sh runs
# them): the comparison and its test, and the command that compares two results folders.
add_library(avcosim_metrics_comparison STATIC metrics_comparison.cpp)
target_link_libraries(avcosim_metrics_comparison PUBLIC nlohmann_json::nlohmann_json)

add_executable(avcosim-compare-metrics compare_study_metrics.cpp)
target_link_libraries(avcosim-compare-metrics PRIVATE avcosim_metrics_comparison)

add_executable(metrics_comparison_test metrics_comparison_test.cpp)
target_link_libraries(metrics_comparison_test PRIVATE avcosim_metrics_comparison GTest::gtest_main)
add_test(NAME study_metrics.comparison COMMAND metrics_comparison_test)
