// Every adaptive unit refuses a communication step that is not a whole number of 1/1600 s
// periods, and a missing FIR file is fmi2Error with a message naming the parameter, not a crash.
#include "tests/adaptive_units/unit_harness.hpp"

#include "master/importer/import_error.hpp"

#include <gtest/gtest.h>

namespace avcosim::adaptive_units_test {
namespace {

struct UnitCase {
    const char* modelIdentifier;
    const char* fileParameter;  // the FIR file parameter whose missing file is tested
};

class EveryAdaptiveUnit : public testing::TestWithParam<UnitCase> {};

TEST_P(EveryAdaptiveUnit, RefusesAnotherStepSize) {
    auto unit = instantiate(GetParam().modelIdentifier, {});
    unit.exitInitializationMode();
    try {
        unit.doStep(0.0, 1e-3);
        FAIL() << "a step of 1 ms was accepted";
    } catch (const importer::FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find("1600 Hz"), std::string::npos) << e.what();
    }
}

TEST_P(EveryAdaptiveUnit, MissingFirFileIsAnErrorNamingTheParameter) {
    auto unit = instantiate(GetParam().modelIdentifier, {{GetParam().fileParameter, "/nonexistent/path.json"}});
    try {
        unit.exitInitializationMode();
        FAIL() << "a missing FIR file was accepted";
    } catch (const importer::FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find(GetParam().fileParameter), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/nonexistent/path.json"), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Units, EveryAdaptiveUnit,
                         testing::Values(UnitCase{"NlmsIdentifier", "trueResponseFile"},
                                         UnitCase{"FxlmsController", "secondaryPathFile"},
                                         UnitCase{"FeedbackFxlmsController", "secondaryPathFile"},
                                         UnitCase{"RlsFeedforwardController", "couplingPathFile"}),
                         [](const testing::TestParamInfo<UnitCase>& info) { return std::string(info.param.modelIdentifier); });

}  // namespace
}  // namespace avcosim::adaptive_units_test
