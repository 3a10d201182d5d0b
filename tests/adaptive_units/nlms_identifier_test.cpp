// NlmsIdentifier through its packed FMU: identifies a known FIR path fed back to it, writes the
// estimate the core NLMS reaches on the same excitation when the run ends, and reports the
// misalignment; never writes into its own resources/.
#include "tests/adaptive_units/unit_harness.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "master/importer/import_error.hpp"

#include <gtest/gtest.h>

namespace avcosim::adaptive_units_test {
namespace {

TEST(AdaptiveUnits, NlmsIdentifierWritesTheCoreEstimateOfAKnownPath) {
    const std::vector<double> truth = ringingPath();
    const int samples = 6000;
    const auto estimateFile = std::filesystem::path(testing::TempDir()) / "adaptive_units_estimate.json";
    std::filesystem::remove(estimateFile);
    auto unit = instantiate("NlmsIdentifier",
                            {{"length", "40"}, {"stepSize", "0.5"}, {"estimateFile", estimateFile.string()},
                             {"trueResponseFile", writeFir("nlms_truth", truth).string()}});
    unit.exitInitializationMode();
    adaptive::Nlms core({.length = 40, .stepSize = 0.5});
    adaptive::PathContribution path(truth, "path");
    for (int n = 0; n < samples; ++n) {
        // The response at sample n comes from the excitation held before it (h[0] = 0 here).
        const double excitation = getReal(unit, "excitation");
        const double response = path.predicted();
        setReal(unit, "response", response);
        unit.doStep(n * kPeriod, kPeriod);
        core.adapt(excitation, response);
        path.record(excitation);
    }
    EXPECT_LT(getReal(unit, "misalignment"), -40.0);
    // Written at the end of the run, not before.
    EXPECT_FALSE(std::filesystem::exists(estimateFile));
    unit.terminate();
    const adaptive::FirModel written = adaptive::readFirFile(estimateFile);
    ASSERT_EQ(written.taps.size(), 40u);
    for (std::size_t k = 0; k < 40; ++k) EXPECT_NEAR(written.taps[k], core.weights()[k], 1e-13) << "tap " << k;
    EXPECT_LT(adaptive::misalignmentDb(written.taps, truth), -40.0);
}

// The FMU's own resources/ is not the place for an estimate, and with no estimateFile (the
// default) a whole run writes nothing there.
TEST(AdaptiveUnits, NlmsIdentifierWritesNothingIntoItsResources) {
    const auto resources = packedUnit("NlmsIdentifier")->resourceDirectory();
    for (const auto& inside : {resources / "estimate.json", resources / "sub" / ".." / "estimate.json"}) {
        auto unit = instantiate("NlmsIdentifier", {{"estimateFile", inside.string()}});
        try {
            unit.exitInitializationMode();
            FAIL() << "an estimateFile inside resources/ was accepted: " << inside;
        } catch (const importer::FmiCallError& e) {
            EXPECT_EQ(e.status, fmi2Error);
            EXPECT_NE(std::string(e.what()).find("estimateFile"), std::string::npos) << e.what();
        }
    }
    const auto before = std::distance(std::filesystem::directory_iterator(resources), {});
    auto unit = instantiate("NlmsIdentifier", {});
    unit.exitInitializationMode();
    for (int n = 0; n < 100; ++n) unit.doStep(n * kPeriod, kPeriod);
    unit.terminate();
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(resources), {}), before);
}

}  // namespace
}  // namespace avcosim::adaptive_units_test
