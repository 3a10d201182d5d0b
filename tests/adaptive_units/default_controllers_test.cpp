// Each adaptive controller unit on its defaults alone (no start value set) controls the plant its
// shipped estimates describe: in a loop whose paths are those estimates (the FIR model of the
// adaptive-study plant, as the study's FIR loop), it attenuates a two-tone disturbance within its
// DefaultExperiment.
#include "tests/adaptive_units/unit_harness.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::adaptive_units_test {
namespace {

struct DefaultCase {
    const char* unit;
    const char* secondaryFile;  // its default secondaryPathFile
    const char* couplingFile;   // its default couplingPathFile (nullptr: the unit has none)
    bool takesReference;
};

class DefaultController : public testing::TestWithParam<DefaultCase> {};

// Mean square of twoSines: 1/2 + 0.25/2.
constexpr double kDisturbancePower = 0.625;

TEST_P(DefaultController, AttenuatesWithinItsDefaultExperiment) {
    const DefaultCase& c = GetParam();
    const auto& fmu = packedUnit(c.unit);
    const auto fir = [&](const char* file) { return adaptive::readFirFile(fmu->resourceDirectory() / file).taps; };
    adaptive::PathContribution secondary(fir(c.secondaryFile), "secondary");
    adaptive::PathContribution coupling(c.couplingFile ? fir(c.couplingFile) : std::vector<double>{0.0}, "coupling");
    auto unit = instantiate(c.unit, {});
    unit.exitInitializationMode();
    const int samples = int(std::lround(*fmu->description().stopTime / kPeriod));
    const int window = 16000;  // the last 10 s
    double closedPower = 0.0;
    for (int n = 0; n < samples; ++n) {
        const double d = twoSines(n * kPeriod);
        const double e = d + secondary.predicted();
        setReal(unit, "e", e);
        if (c.takesReference) setReal(unit, "x", d + coupling.predicted());
        unit.doStep(n * kPeriod, kPeriod);
        const double u = getReal(unit, "u");
        secondary.record(u);
        coupling.record(u);
        if (n >= samples - window) closedPower += e * e / window;
    }
    const double attenuationDb = 10.0 * std::log10(kDisturbancePower / closedPower);
    RecordProperty("attenuation_db", std::to_string(attenuationDb));
    // At least half the disturbance power removed: a controller that did nothing would give 0 dB.
    EXPECT_GT(attenuationDb, 3.0);
}

INSTANTIATE_TEST_SUITE_P(
    Units, DefaultController,
    testing::Values(DefaultCase{"FxlmsController", controllers::kSecondaryPath800.file, nullptr, true},
                    DefaultCase{"FeedbackFxlmsController", controllers::kSecondaryPath1600.file, nullptr, false},
                    DefaultCase{"RlsFeedforwardController", controllers::kSecondaryPath800.file,
                                controllers::kCouplingPath1600.file, true}),
    [](const testing::TestParamInfo<DefaultCase>& info) { return std::string(info.param.unit); });

}  // namespace
}  // namespace avcosim::adaptive_units_test
