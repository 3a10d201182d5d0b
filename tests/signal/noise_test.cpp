#include "core/signal/coloured_noise.hpp"
#include "core/signal/gaussian_noise.hpp"
#include "core/signal/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace avcosim::signal {
namespace {

TEST(GaussianNoise, SameSeedSameSequenceAndRightSpread) {
    GaussianNoise a(2.0, 11), b(2.0, 11), c(2.0, 12);
    std::vector<double> x(200000);
    bool differs = false;
    for (auto& v : x) {
        v = a.next();
        EXPECT_EQ(v, b.next());
        differs = differs || v != c.next();
    }
    EXPECT_TRUE(differs);
    EXPECT_NEAR(mean(x), 0.0, 0.02);               // 5 standard errors: 5 * 2 / sqrt(2e5)
    EXPECT_NEAR(std::sqrt(variance(x)), 2.0, 0.02);
}

TEST(GaussianNoise, RestoredStateContinuesTheSequence) {
    GaussianNoise a(1.0, 5);
    a.next();  // leaves a spare sample cached inside the distribution
    const auto saved = a.saveState();
    const double n1 = a.next(), n2 = a.next(), n3 = a.next();
    GaussianNoise b(1.0, 99);
    b.loadState(saved);
    EXPECT_EQ(b.next(), n1);
    EXPECT_EQ(b.next(), n2);
    EXPECT_EQ(b.next(), n3);
    EXPECT_THROW(b.loadState("garbage"), std::invalid_argument);
}

TEST(GaussianNoise, RejectsNegativeDeviation) { EXPECT_THROW(GaussianNoise(-1.0, 0), std::invalid_argument); }

TEST(ColouredNoise, StepResponseOfTheHeldSampleIsExact) {
    // One white sample w held for h: the output of gain/(s+pole) is gain/pole (1 - exp(-pole h)) w.
    ColouredNoise coloured(1.0, 8.0, 10.0, 4);
    GaussianNoise white(1.0, 4);
    const double w = white.next();
    EXPECT_NEAR(coloured.advance(0.01), 0.8 * (1 - std::exp(-0.1)) * w, 1e-16);
}

TEST(ColouredNoise, StationaryVarianceMatchesTheDiscreteFilter) {
    // x+ = a x + g w: stationary variance g^2 / (1 - a^2).
    const double gain = 0.25, pole = 0.25, h = 0.05;
    ColouredNoise coloured(1.0, gain, pole, 21);
    std::vector<double> x(400000);
    for (auto& v : x) v = coloured.advance(h);
    const double a = std::exp(-pole * h), g = gain / pole * (1 - a);
    const double expected = g * g / (1 - a * a);
    // The filter's time constant of 4 s spans 80 samples: ~5000 independent stretches, ~3 % scatter.
    EXPECT_NEAR(variance(std::span(x).subspan(2000)), expected, 0.1 * expected);
}

TEST(ColouredNoise, SaveAndLoadReproduce) {
    ColouredNoise a(1.0, 8.0, 10.0, 2);
    for (int i = 0; i < 10; ++i) a.advance(1.0 / 1600);
    const auto saved = a.saveState();
    const double atSave = a.value();
    std::vector<double> first;
    for (int i = 0; i < 10; ++i) first.push_back(a.advance(1.0 / 1600));
    ColouredNoise b(1.0, 8.0, 10.0, 77);
    b.loadState(saved);
    EXPECT_EQ(b.value(), atSave);
    for (double v : first) EXPECT_EQ(b.advance(1.0 / 1600), v);
}

TEST(ColouredNoise, RejectsUnstablePole) { EXPECT_THROW(ColouredNoise(1.0, 1.0, 0.0, 0), std::invalid_argument); }

}  // namespace
}  // namespace avcosim::signal
