// The campaign's parts on known inputs: plant sampling (ranges, independence from the order of
// draws, tied springs), the case numbering, the stability verdict, quantiles, the statistics and
// the results files (partial lines skipped, appends after them on lines of their own).
#include "core/plant/structure_loader.hpp"
#include "master/campaign/campaign_cases.hpp"
#include "master/campaign/controller_statistics.hpp"
#include "master/campaign/plant_sample.hpp"
#include "master/campaign/results_log.hpp"
#include "master/campaign/run_stability.hpp"
#include "master/studies/common/fmu_locator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace {

using namespace avcosim::campaign;

PlantSample nominal() {
    return nominalPlant(avcosim::plant::loadStructure(avcosim::master::plantStructureFile("adaptive_study")));
}

void expectWithin(double value, double nominalValue, double relative) {
    EXPECT_GE(value, nominalValue * (1.0 - relative));
    EXPECT_LE(value, nominalValue * (1.0 + relative));
}

TEST(PlantSampling, EveryParameterStaysInItsRangeAndTheDelayTakesBothValues) {
    const PlantSample n = nominal();
    int delayed = 0;
    for (std::uint64_t p = 0; p < 200; ++p) {
        const PlantSample s = samplePlant(n, 7, p, SpringSampling::independent);
        for (std::size_t i = 0; i < 4; ++i) {
            expectWithin(s.stiffness[i], n.stiffness[i], kRanges.stiffness);
            expectWithin(s.damping[i], n.damping[i], kRanges.damping);
        }
        for (std::size_t i = 0; i < 3; ++i) expectWithin(s.mass[i], n.mass[i], kRanges.mass);
        expectWithin(s.actuatorGain, n.actuatorGain, kRanges.actuatorGain);
        expectWithin(s.actuatorPole, n.actuatorPole, kRanges.actuatorPole);
        ASSERT_TRUE(s.delaySamples == 0 || s.delaySamples == 1);
        delayed += s.delaySamples;
    }
    // Binomial(200, 1/2): 100 +- 7; 60..140 is over five standard deviations.
    EXPECT_GT(delayed, 60);
    EXPECT_LT(delayed, 140);
}

TEST(PlantSampling, APlantDependsOnTheSeedAndItsIndexOnly) {
    const PlantSample n = nominal();
    const PlantSample later = samplePlant(n, 3, 17, SpringSampling::independent);
    for (std::uint64_t p = 0; p < 17; ++p) samplePlant(n, 3, p, SpringSampling::independent);
    EXPECT_EQ(toJson(samplePlant(n, 3, 17, SpringSampling::independent)), toJson(later));
    EXPECT_NE(toJson(samplePlant(n, 3, 16, SpringSampling::independent)), toJson(later));
    EXPECT_NE(toJson(samplePlant(n, 4, 17, SpringSampling::independent)), toJson(later));
}

TEST(PlantSampling, TiedSpringsShareOneStiffnessAndOneDamping) {
    const PlantSample n = nominal();
    const PlantSample tied = samplePlant(n, 1, 5, SpringSampling::tied);
    for (std::size_t i = 1; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(tied.stiffness[i] / n.stiffness[i], tied.stiffness[0] / n.stiffness[0]);
        EXPECT_DOUBLE_EQ(tied.damping[i] / n.damping[i], tied.damping[0] / n.damping[0]);
    }
    const PlantSample independent = samplePlant(n, 1, 5, SpringSampling::independent);
    EXPECT_NE(independent.stiffness[0], independent.stiffness[1]);
}

TEST(PlantSampling, SettingsCarryEveryValueAndTheDelayInSteps) {
    PlantSample s = nominal();
    s.delaySamples = 1;
    const auto settings = plantSettings(s, 9, 1.0 / 1600.0);
    EXPECT_EQ(settings.springStiffness.size(), 4u);
    EXPECT_EQ(settings.cartMass.size(), 3u);
    ASSERT_TRUE(settings.inputDelay.has_value());
    EXPECT_DOUBLE_EQ(*settings.inputDelay, 1.0 / 1600.0);
    s.delaySamples = 0;
    EXPECT_FALSE(plantSettings(s, 9, 1.0 / 1600.0).inputDelay.has_value());
}

TEST(CaseNumbering, KeysRoundTripAndPointToTheirOpenLoop) {
    for (std::size_t i = 0; i < caseCount(4); ++i) {
        const CaseKey k = caseKey(i);
        EXPECT_EQ((k.plant * kDisturbances.size() + k.disturbance) * kControllers.size() + k.controller, i);
        const CaseKey open = caseKey(openLoopCase(k));
        EXPECT_EQ(open.controller, kOpenLoop);
        EXPECT_EQ(open.plant, k.plant);
        EXPECT_EQ(open.disturbance, k.disturbance);
    }
}

// 3 s at 1600 Hz of a sine of amplitude a(t), and zero u and fs.
struct SineRun {
    std::vector<double> am2, zero;
};
SineRun sineRun(double (*amplitude)(double)) {
    SineRun r;
    for (int k = 0; k < 4800; ++k) {
        const double t = k / 1600.0;
        r.am2.push_back(amplitude(t) * std::sin(2 * std::numbers::pi * 37.0 * t));
    }
    r.zero.assign(r.am2.size(), 0.0);
    return r;
}

TEST(Stability, AStationaryResidualIsStableAGrowingOneIsNot) {
    const avcosim::master::Window w{1.0, 3.0};
    const SineRun steady = sineRun([](double) { return 1.0; });
    EXPECT_TRUE(judgeStability(steady.am2, steady.zero, steady.zero, w, 1600.0).stable);
    // Growing by e^(0.9 s * 1/s) = 2.46 between the halves of the window: above the limit 2.
    const SineRun growing = sineRun([](double t) { return std::exp(0.9 * t); });
    const auto verdict = judgeStability(growing.am2, growing.zero, growing.zero, w, 1600.0);
    EXPECT_FALSE(verdict.stable);
    EXPECT_NEAR(verdict.growth, std::exp(0.9), 0.05);
    EXPECT_FALSE(verdict.reason.empty());
    // Growing by e^0.5 = 1.65: a decaying transient or a slow drift, not judged unstable.
    const SineRun slow = sineRun([](double t) { return std::exp(0.5 * t); });
    EXPECT_TRUE(judgeStability(slow.am2, slow.zero, slow.zero, w, 1600.0).stable);
}

TEST(Stability, ANonFiniteValueAnywhereIsUnstable) {
    SineRun r = sineRun([](double) { return 1.0; });
    r.zero[100] = NAN;
    const auto verdict = judgeStability(r.am2, r.am2, r.zero, {1.0, 3.0}, 1600.0);
    EXPECT_FALSE(verdict.stable);
    EXPECT_NE(verdict.reason.find("fs"), std::string::npos);
}

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
    const std::vector<double> v{1, 2, 3, 4, 5};
    EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
    EXPECT_DOUBLE_EQ(quantile(v, 0.05), 1.2);
    EXPECT_DOUBLE_EQ(quantile(v, 0.95), 4.8);
    EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
}

CaseResult stable(std::size_t index, double variance) {
    return {index, CaseStatus::stable, "", CaseFigures{variance, 1.0, 1.0, 1.0}, 0.0};
}

TEST(Statistics, AttenuationAgainstTheSamePlantsOpenLoopAndTheWorstPlant) {
    // Two plants; every open loop has variance 100; hinf attains 1 (20 dB) and 10 (10 dB) under
    // the periodic disturbance, rls fails on plant 1's periodic case.
    std::vector<CaseResult> results;
    for (std::size_t i = 0; i < caseCount(2); ++i) results.push_back(stable(i, 100.0));
    results[1] = stable(1, 1.0);
    results[7] = stable(7, 10.0);
    results[8] = {8, CaseStatus::failed, "unit error", std::nullopt, 0.0};
    const auto stats = controllerStatistics(results);
    ASSERT_EQ(stats.size(), 4u);
    const ControllerStatistics& hinfPeriodic = stats[0];
    EXPECT_EQ(hinfPeriodic.stable, 2u);
    ASSERT_TRUE(hinfPeriodic.attenuation.has_value());
    EXPECT_NEAR(hinfPeriodic.attenuation->median, 15.0, 1e-12);
    EXPECT_EQ(hinfPeriodic.worstCase, 7u);
    const ControllerStatistics& rlsPeriodic = stats[2];
    EXPECT_EQ(rlsPeriodic.failed, 1u);
    EXPECT_EQ(rlsPeriodic.attenuationDb.size(), 1u);
    EXPECT_EQ(rlsPeriodic.worstCase, 8u);
}

TEST(ResultsFiles, APartialLastLineIsSkippedAndTheNextCaseGoesOnALineOfItsOwn) {
    const auto folder = std::filesystem::temp_directory_path() / "avcosim_campaign_results_files";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    {
        ResultsLog log(folder, 0);
        log.append(stable(0, 1.0));
        log.append(stable(1, 2.0));
    }
    // A kill in the middle of the third line.
    const std::string whole = toJson(stable(2, 3.0), true).dump();
    std::ofstream(folder / "cases-0.jsonl", std::ios::app) << whole.substr(0, whole.size() / 2);
    FinishedCases read = readFinishedCases(folder, 10);
    EXPECT_EQ(read.byIndex.size(), 2u);
    EXPECT_EQ(read.skippedLines, 1u);
    {
        ResultsLog log(folder, 0);
        log.append(stable(2, 3.0));
    }
    read = readFinishedCases(folder, 10);
    ASSERT_EQ(read.byIndex.size(), 3u);
    EXPECT_EQ(read.byIndex.at(2).figures->residualVariance, 3.0);
    // A case beyond the campaign's count is not one of its cases.
    EXPECT_EQ(readFinishedCases(folder, 2).byIndex.size(), 2u);
    std::filesystem::remove_all(folder);
}

}  // namespace
