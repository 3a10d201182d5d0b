// The comparison of two metrics.json files: it must find a changed figure, a missing or extra
// key, a changed string, and leave the timings out.
#include "tests/study_metrics/metrics_comparison.hpp"

#include <gtest/gtest.h>

namespace avcosim::study_metrics {
namespace {

nlohmann::json study() {
    return nlohmann::json::parse(R"({
        "study": "s",
        "figures": {
            "rms_x2": {"value": 0.0123456789012345, "unit": "m", "window": [10.0, 100.0]},
            "hinf_synthesis_time": {"value": 1.5, "unit": "s"},
            "robust_core_step_time": {"value": 2.5, "unit": "us"}
        },
        "hinf": {"gamma": 0.3454, "dk_seconds": 12.0, "order": 11, "kind": "mixed"},
        "rls": {"continuous": {"seconds_per_sample": 3e-6, "enable_time": 32.0, "time_to_3db_s": 1.25}},
        "open_loop": {"x2": null}
    })");
}

TEST(MetricsComparison, EqualFilesAgreeAndTimingsAreLeftOut) {
    const auto a = study();
    auto b = study();
    b["figures"]["hinf_synthesis_time"]["value"] = 99.0;
    b["hinf"]["dk_seconds"] = 1.0;
    b["rls"]["continuous"]["seconds_per_sample"] = 1.0;
    const Comparison c = compareMetrics(a, b, 1e-12);
    EXPECT_TRUE(c.differences.empty()) << c.differences.front();
    EXPECT_EQ(c.timingsSkipped, 6u);  // two timing figures of two leaves each, and two timing keys
    EXPECT_EQ(c.compared, 11u);
}

TEST(MetricsComparison, ARelativeChangeAboveTheToleranceIsADifference) {
    auto b = study();
    b["figures"]["rms_x2"]["value"] = 0.0123456789012345 * (1.0 + 1e-11);
    EXPECT_EQ(compareMetrics(study(), b, 1e-12).differences.size(), 1u);
    b["figures"]["rms_x2"]["value"] = 0.0123456789012345 * (1.0 + 1e-13);
    EXPECT_TRUE(compareMetrics(study(), b, 1e-12).differences.empty());
}

TEST(MetricsComparison, DeterministicFiguresNamedLikeTimesAreCompared) {
    auto b = study();
    b["rls"]["continuous"]["enable_time"] = 31.0;
    b["rls"]["continuous"]["time_to_3db_s"] = 1.5;
    EXPECT_EQ(compareMetrics(study(), b, 1e-12).differences.size(), 2u);
}

TEST(MetricsComparison, MissingExtraAndChangedLeavesAreDifferences) {
    auto b = study();
    b["hinf"].erase("order");
    b["hinf"]["extra"] = 1;
    b["hinf"]["kind"] = "complex";
    b["open_loop"]["x2"] = 0.0;
    b["figures"]["rms_x2"]["window"] = {10.0};
    EXPECT_EQ(compareMetrics(study(), b, 1e-12).differences.size(), 5u);
}

TEST(MetricsComparison, TimingPaths) {
    EXPECT_TRUE(isTiming({"mu_mixed", "dk_seconds"}));
    EXPECT_TRUE(isTiming({"figures", "periodic_robust_cosim_time_per_sample", "value"}));
    EXPECT_TRUE(isTiming({"figures", "clock_read_time", "value"}));
    EXPECT_FALSE(isTiming({"figures", "rms_x2_open", "value"}));
    EXPECT_FALSE(isTiming({"fxlms", "fir", "enable_time"}));
}

}  // namespace
}  // namespace avcosim::study_metrics
