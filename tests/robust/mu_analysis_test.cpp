#include "core/robust/mu_analysis.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace avcosim::robust {
namespace {

using cd = std::complex<double>;

TEST(MuAnalysis, RealScalarFeedbackDestabilisesAtTheExactSize) {
    // M(s) = 2/(s+1) with a real delta: the loop pole s = 2 delta - 1 reaches the axis at delta = 0.5,
    // so mu is 2 at omega = 0 and 0 elsewhere (M is not real there).
    const auto M = testing::makeSystem(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                                       Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Zero(1, 1));
    const MuAnalysis mu = muAnalysis(M, {{BlockKind::RepeatedReal, 1}}, {0.0, 0.5, 1.0, 10.0});
    EXPECT_NEAR(mu.peakUpper, 2.0, 1e-9);
    EXPECT_NEAR(mu.peakLower, 2.0, 1e-12);
    EXPECT_EQ(mu.peakLowerFrequency, 0.0);
    EXPECT_NEAR(mu.guaranteedMargin(), 0.5, 1e-9);
    EXPECT_NEAR(mu.points[0].perturbation(0, 0).real(), 0.5, 1e-12);
    EXPECT_EQ(mu.points[2].lower, 0.0);
}

TEST(MuAnalysis, ComplexScalarIsTheGainAtEachFrequency) {
    const auto M = testing::secondOrder(1.0, 0.1);
    const std::vector<double> grid{0.1, 0.5, 1.0, 2.0};
    const MuAnalysis mu = muAnalysis(M, {{BlockKind::ComplexFull, 1}}, grid);
    for (const auto& p : mu.points) {
        const double gain = 1.0 / std::abs(cd(1.0 - p.frequency * p.frequency, 0.2 * p.frequency));
        EXPECT_NEAR(p.upper, gain, 1e-9 * gain);
        EXPECT_NEAR(p.lower, gain, 1e-9 * gain);
    }
}

TEST(MuAnalysis, LowerBoundPerturbationPutsALoopPoleOnTheAxis) {
    // With M = C (sI - A)^-1 B, det(I - M(jw) Delta) = 0 iff A + B Delta C has the eigenvalue jw.
    std::mt19937 rng(3);
    auto M = testing::randomStable(4, 3, 3, rng, 0.3);
    M.D.setZero();
    const BlockStructure blocks{{BlockKind::RepeatedReal, 1}, {BlockKind::ComplexFull, 2}};
    std::vector<double> grid;
    for (int i = 0; i <= 40; ++i) grid.push_back(std::pow(10.0, -1.0 + 2.0 * i / 40));
    const MuAnalysis mu = muAnalysis(M, blocks, grid);
    ASSERT_GT(mu.peakLower, 0.0);
    EXPECT_LE(mu.peakLower, mu.peakUpper * (1 + 1e-6));
    for (const auto& p : mu.points) {
        if (p.lower == 0.0) continue;
        const Eigen::MatrixXcd closed = M.A.cast<cd>() + M.B.cast<cd>() * p.perturbation * M.C.cast<cd>();
        const Eigen::VectorXcd eig = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(closed).eigenvalues();
        const double distance = (eig.array() - cd(0.0, p.frequency)).abs().minCoeff();
        EXPECT_LT(distance, 1e-7 * (1 + p.frequency)) << "omega " << p.frequency;
    }
}

TEST(MuAnalysis, UnstableOrMismatchedSystemsAreRejected) {
    const auto unstable = testing::makeSystem(Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                              Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(muAnalysis(unstable, {{BlockKind::ComplexFull, 1}}, {1.0}), std::invalid_argument);
    const auto stable = testing::secondOrder(1.0, 0.5);
    EXPECT_THROW(muAnalysis(stable, {{BlockKind::ComplexFull, 2}}, {1.0}), std::invalid_argument);
    EXPECT_THROW(muAnalysis(stable, {{BlockKind::ComplexFull, 1}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
