// The peak over frequency against closed forms: a resonance between grid points, a peak at
// omega = 0 below the grid and one at omega -> infinity above it; and the lower bound's
// certificate substituted back.
#include "core/robust/frequency_response.hpp"
#include "core/robust/mu_peak.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

const BlockStructure kComplexScalar{{BlockKind::ComplexFull, 1}};

TEST(MuPeak, FindsAResonanceBetweenGridPoints) {
    // |M(j w)| of wn^2 / (s^2 + 2 zeta wn s + wn^2) peaks at 1 / (2 zeta sqrt(1 - zeta^2)) at
    // w = wn sqrt(1 - 2 zeta^2); the grid below steps over it by about 30 %.
    const double wn = 3.0, zeta = 0.02;
    const auto M = testing::secondOrder(wn, zeta);
    const MuAnalysis grid = muAnalysis(M, kComplexScalar, {0.5, 1.0, 2.0, 2.6, 3.4, 4.5, 6.0});
    const MuPeak peak = muPeak(M, kComplexScalar, grid);
    const double exact = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta)), at = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
    EXPECT_LT(grid.peakUpper, 0.5 * exact) << "the grid misses the peak: the test shows nothing";
    // A bracket of 1e-4 in frequency on a peak of half-width zeta wn: the value to ~(1e-4/zeta)^2.
    EXPECT_NEAR(peak.upper, exact, 1e-4 * exact);
    EXPECT_NEAR(peak.upperFrequency, at, 2e-4 * at);
    EXPECT_LE(peak.upper, exact * (1 + 1e-9)) << "an upper bound of a complex scalar is the gain itself";
    EXPECT_NEAR(peak.lower, exact, 1e-4 * exact);
    EXPECT_EQ(peak.frequencyTolerance, 1e-4);
    EXPECT_GT(peak.evaluations, 0);
}

TEST(MuPeak, EvaluatesTheLimitsBelowAndAboveTheGrid) {
    // 1 / (s + 1) is largest at w = 0; s / (s + 1) approaches 1 as w grows.
    const auto low = testing::makeSystem(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                                         Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    const MuPeak atZero = muPeak(low, kComplexScalar, muAnalysis(low, kComplexScalar, {1.0, 3.0, 10.0}));
    EXPECT_NEAR(atZero.upper, 1.0, 1e-9);
    EXPECT_EQ(atZero.upperFrequency, 0.0);
    const auto high = testing::makeSystem(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                                          Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1));
    const MuPeak atInfinity = muPeak(high, kComplexScalar, muAnalysis(high, kComplexScalar, {0.1, 1.0, 3.0}));
    EXPECT_NEAR(atInfinity.upper, 1.0, 1e-9);
    EXPECT_TRUE(std::isinf(atInfinity.upperFrequency));
}

TEST(MuPeak, ItsLowerBoundsPerturbationMakesTheLoopSingular) {
    // Two real scalars and a complex one on a random stable system: the reported perturbation,
    // put back at the reported frequency, makes I - M Delta singular.
    std::mt19937 rng(7);
    const auto M = testing::randomStable(6, 3, 3, rng);
    const BlockStructure blocks{{BlockKind::RepeatedReal, 1}, {BlockKind::RepeatedReal, 1}, {BlockKind::ComplexFull, 1}};
    std::vector<double> frequencies;
    for (int i = 0; i < 25; ++i) frequencies.push_back(0.01 * std::pow(10.0, i / 6.0));
    const MuPeak peak = muPeak(M, blocks, muAnalysis(M, blocks, frequencies));
    ASSERT_GT(peak.lower, 0.0);
    ASSERT_EQ(peak.perturbation.rows(), 3);
    EXPECT_NEAR(perturbationSize(peak.perturbation, blocks), 1.0 / peak.lower, 1e-9 / peak.lower);
    EXPECT_LE(peak.lower, peak.upper * (1 + 1e-9));
    const Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(3, 3) - FrequencyResponse(M).at(peak.lowerFrequency) * peak.perturbation;
    const double smallest = Eigen::JacobiSVD<Eigen::MatrixXcd>(loop).singularValues().minCoeff();
    EXPECT_LT(smallest, 1e-10 * (1.0 + FrequencyResponse(M).maxSingularValue(peak.lowerFrequency) / peak.lower));
}

}  // namespace
}  // namespace avcosim::robust
