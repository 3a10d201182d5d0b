// A communication step of k sample periods runs k samples with the inputs held: the same outputs,
// bit for bit, as k steps of one period with the same inputs. So an importer that steps a unit by
// a multiple of its period (FMPy caps a run's output points at 1000 by doubling the interval
// from the DefaultExperiment's step) runs it, where a step of a fraction of a period is refused
// (unit_errors_test).
#include "tests/adaptive_units/unit_harness.hpp"

#include <gtest/gtest.h>

namespace avcosim::adaptive_units_test {
namespace {

struct UnitCase {
    const char* modelIdentifier;
    std::vector<const char*> inputs;
    const char* output;
    std::vector<std::pair<std::string, std::string>> startValues;  // a controller engages mid-run
    // 128: 0.08 s, as FMPy steps a 60 s DefaultExperiment. The RLS fit with its reference held
    // over that many samples is singular and its divergence guard stops it, so it takes 4.
    int samplesPerStep;
};

class WholePeriodSteps : public testing::TestWithParam<UnitCase> {};

TEST_P(WholePeriodSteps, EqualThatManyOnePeriodStepsWithHeldInputs) {
    const UnitCase& c = GetParam();
    constexpr double kPeriod = 1.0 / 1600.0;
    const int kSamplesPerStep = c.samplesPerStep;
    auto whole = instantiate(c.modelIdentifier, c.startValues);
    auto single = instantiate(c.modelIdentifier, c.startValues);
    whole.exitInitializationMode();
    single.exitInitializationMode();
    double t = 0.0;
    for (int step = 0; step < 512 / kSamplesPerStep; ++step) {
        for (auto* unit : {&whole, &single})
            for (std::size_t i = 0; i < c.inputs.size(); ++i) setReal(*unit, c.inputs[i], twoSines(t + 0.3 * i));
        whole.doStep(t, kSamplesPerStep * kPeriod);
        for (int k = 0; k < kSamplesPerStep; ++k) single.doStep(t + k * kPeriod, kPeriod);
        t += kSamplesPerStep * kPeriod;
        EXPECT_EQ(getReal(whole, c.output), getReal(single, c.output)) << c.modelIdentifier << " at t = " << t;
    }
    EXPECT_NE(getReal(whole, c.output), 0.0) << "the unit did nothing: the comparison shows nothing";
}

INSTANTIATE_TEST_SUITE_P(Units, WholePeriodSteps,
                         testing::Values(UnitCase{"NlmsIdentifier", {"response"}, "excitation", {}, 128},
                                         UnitCase{"FxlmsController", {"x", "e"}, "u", {{"enableTime", "0.05"}}, 128},
                                         UnitCase{"FeedbackFxlmsController", {"e"}, "u", {{"enableTime", "0.05"}}, 128},
                                         UnitCase{"RlsFeedforwardController", {"x", "e"}, "u", {{"enableTime", "0.05"}}, 4}),
                         [](const testing::TestParamInfo<UnitCase>& info) { return std::string(info.param.modelIdentifier); });

}  // namespace
}  // namespace avcosim::adaptive_units_test
