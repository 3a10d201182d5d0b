// Short co-simulated runs of each controller through the packed units: bounded, the residual
// smaller than open loop with the same disturbance and sensor noise, and the study's verdict.
#include "core/adaptive/fir_file.hpp"
#include "core/comparison_design/wideband_hinf_design.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/plant/structure_loader.hpp"
#include "core/signal/coloured_noise.hpp"
#include "core/signal/metrics.hpp"
#include "master/studies/common/plant_paths.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/studies/comparison/compared_controllers.hpp"
#include "master/studies/comparison/comparison_run.hpp"
#include "master/studies/comparison/control_scores.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace avcosim;
using namespace avcosim::master::comparison;

constexpr double kStop = 6.0;
constexpr master::Window kWindow{3.0, kStop};

class ShortRuns : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("avcosim_comparison_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(folder_);
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    // Bounded and attenuating against the open loop of the same disturbance.
    void expectAttenuates(const DisturbanceCase& disturbance, const ComparedController& controller, double minDb) {
        const RunRecord open = runComparison(folder_, "open", disturbance, nullptr, kStop, 3);
        const RunRecord closed = runComparison(folder_, "closed", disturbance, &controller, kStop, 3);
        ASSERT_EQ(closed.am2.size(), open.am2.size());
        using master::inWindow;
        const auto peak = [](std::span<const double> x) {
            double p = 0.0;
            for (const double v : x) p = std::max(p, std::abs(v));
            return p;
        };
        EXPECT_LT(peak(inWindow(closed.am2, kWindow, 1600.0)), peak(inWindow(open.am2, kWindow, 1600.0)));
        // Bounded: the command does not grow over the scored window.
        const double early = signal::rms(inWindow(closed.u, {kWindow.from, kWindow.from + 1.0}, 1600.0));
        const double late = signal::rms(inWindow(closed.u, {kStop - 1.0, kStop}, 1600.0));
        EXPECT_TRUE(std::isfinite(late));
        EXPECT_LT(late, 2.0 * early);
        const ControlScores s = scoreAgainstOpen(open, closed, kWindow, 1600.0);
        EXPECT_GT(s.attenuationDb, minDb);
        EXPECT_GT(s.commandRms, 0.0);
    }

    // The plant path's exact 1600 Hz impulse response (2400 taps) as a FIR file, as the study gives it.
    std::string exactPathFile(const std::string& key) const {
        const auto file = folder_ / (key + ".json");
        adaptive::writeFirFile(file, {master::trueImpulseResponse(master::plantPath(key), 2400), 1600.0});
        return file.string();
    }

    std::filesystem::path folder_;
};

TEST_F(ShortRuns, RobustControllerAttenuatesColouredNoise) {
    const auto design = comparison_design::designWidebandHinf(plant::loadStructure(ADAPTIVE_STUDY_URDF));
    const auto file = folder_ / "controller.json";
    lti::writeStateSpaceJson(design.controller, file);
    const DisturbanceCase periodic = periodicDisturbance(1);
    expectAttenuates(nonPeriodicDisturbance(2, periodic.forceRms, 1.0 / 1600.0), robustController(file.string(), 0.0),
                     6.0);
}

TEST_F(ShortRuns, AdaptiveControllerAttenuatesTheMultisine) {
    expectAttenuates(periodicDisturbance(1), adaptiveController(exactPathFile("secondary"), exactPathFile("coupling"), 0.0),
                     6.0);
}

// The comparison's verdict, as the study states it (adaptive wins on periodic, robust on
// non-periodic disturbances), on short runs of draws the study's report does not use. Measured
// margins: periodic, adaptive 27.1 dB against robust 9.7 dB; coloured noise, robust 13.1 dB
// against adaptive 8.8 dB.
TEST_F(ShortRuns, AdaptiveWinsOnPeriodicAndRobustOnColouredNoise) {
    const auto design = comparison_design::designWidebandHinf(plant::loadStructure(ADAPTIVE_STUDY_URDF));
    const auto controllerFile = folder_ / "controller.json";
    lti::writeStateSpaceJson(design.controller, controllerFile);
    const ComparedController robust = robustController(controllerFile.string(), 0.0);
    const ComparedController adaptive = adaptiveController(exactPathFile("secondary"), exactPathFile("coupling"), 0.0);
    const auto attenuation = [&](const DisturbanceCase& disturbance, const ComparedController& controller) {
        const RunRecord open = runComparison(folder_, "open", disturbance, nullptr, kStop, 3);
        const RunRecord closed = runComparison(folder_, "closed", disturbance, &controller, kStop, 3);
        return scoreAgainstOpen(open, closed, kWindow, 1600.0).attenuationDb;
    };
    const DisturbanceCase periodic = periodicDisturbance(3);
    const DisturbanceCase coloured = nonPeriodicDisturbance(4, periodic.forceRms, 1.0 / 1600.0);
    const double periodicRobust = attenuation(periodic, robust), periodicAdaptive = attenuation(periodic, adaptive);
    const double colouredRobust = attenuation(coloured, robust), colouredAdaptive = attenuation(coloured, adaptive);
    EXPECT_GT(periodicAdaptive, periodicRobust) << "periodic: adaptive " << periodicAdaptive << " dB, robust "
                                                << periodicRobust << " dB";
    EXPECT_GT(colouredRobust, colouredAdaptive) << "coloured noise: robust " << colouredRobust << " dB, adaptive "
                                                << colouredAdaptive << " dB";
}

TEST(Disturbances, ColouredNoiseStdGivesTheRequestedForceRms) {
    // Stationary variance of y' = a y + g w, checked by simulating the recursion.
    const double h = 1.0 / 1600.0, rms = 0.7;
    const double white = whiteStdForColouredRms(rms, h);
    signal::ColouredNoise noise(white, master::kWdistGain, master::kWdistPole, 5);
    std::vector<double> y(400000);
    for (double& v : y) v = noise.advance(h);
    EXPECT_NEAR(signal::rms(std::span<const double>(y).subspan(20000)), rms, 0.03 * rms);
}

TEST(Disturbances, TwelveSeededTonesInTheBand) {
    const auto m = periodicTones(4);
    ASSERT_EQ(m.frequenciesHz.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) {
        EXPECT_GE(m.frequenciesHz[i], 5.0);
        EXPECT_LE(m.frequenciesHz[i], 150.0);
        EXPECT_GE(m.amplitudes[i], 0.1);
        EXPECT_LE(m.amplitudes[i], 0.6);
    }
    EXPECT_EQ(periodicTones(4).phasesRad, m.phasesRad);
    EXPECT_NE(periodicTones(5).frequenciesHz, m.frequenciesHz);
}

}  // namespace
