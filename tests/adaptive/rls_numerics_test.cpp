// RLS against the batch least-squares solution it must equal, and over a million samples.
#include "core/adaptive/rls.hpp"
#include "core/adaptive/tapped_delay_line.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace avcosim::adaptive;

namespace {
// Weighted, regularised least squares, the cost RLS minimises:
// argmin sum_i lambda^(n-1-i) (d_i - w . phi_i)^2 + lambda^n ||w||^2 / p0.
struct BatchLeastSquares {
    BatchLeastSquares(Eigen::Index order, double lambda, double p0)
        : lambda(lambda), p0(p0), R(Eigen::MatrixXd::Zero(order, order)), r(Eigen::VectorXd::Zero(order)) {}
    void add(std::span<const double> phi, double d) {
        const Eigen::Map<const Eigen::VectorXd> p(phi.data(), Eigen::Index(phi.size()));
        R = lambda * R + p * p.transpose();
        r = lambda * r + d * p;
        lambdaPower *= lambda;
    }
    Eigen::MatrixXd normalMatrix() const {
        return R + (lambdaPower / p0) * Eigen::MatrixXd::Identity(R.rows(), R.cols());
    }
    Eigen::VectorXd solution() const { return normalMatrix().ldlt().solve(r); }
    double lambda, p0, lambdaPower = 1.0;
    Eigen::MatrixXd R;
    Eigen::VectorXd r;
};

Eigen::VectorXd asEigen(std::span<const double> v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

// Runs RLS and the batch solution side by side on a noisy FIR identification problem.
double relativeGapToBatch(double lambda, double p0, std::size_t samples) {
    const std::size_t order = 12;
    const auto h = known::decayingResponse(order + 4, 0, 21);  // longer than the filter: a misfit
    const auto input = known::whiteNoise(samples, 22);
    const auto noise = known::whiteNoise(samples, 23, 0.1);
    const auto desired = known::convolve(h, input);
    Rls rls({.order = order, .forgettingFactor = lambda, .initialInverseCovariance = p0});
    BatchLeastSquares batch(Eigen::Index(order), lambda, p0);
    TappedDelayLine regressor(order);
    for (std::size_t n = 0; n < samples; ++n) {
        regressor.push(input[n]);
        rls.update(regressor.window(), desired[n] + noise[n]);
        batch.add(regressor.window(), desired[n] + noise[n]);
    }
    EXPECT_EQ(rls.status(), FilterStatus::running) << rls.message();
    const Eigen::VectorXd exact = batch.solution();
    return (asEigen(rls.weights()) - exact).norm() / exact.norm();
}
}  // namespace

TEST(RlsNumerics, ForgettingFactorOneEqualsBatchLeastSquares) {
    EXPECT_LT(relativeGapToBatch(1.0, 10.0, 2000), 1e-10);
    // A strong prior (tiny p0, as the study's 1/5e7) is part of the same exact cost.
    EXPECT_LT(relativeGapToBatch(1.0, 2e-8, 2000), 1e-10);
}

TEST(RlsNumerics, ForgettingFactorBelowOneEqualsWeightedBatchLeastSquares) {
    EXPECT_LT(relativeGapToBatch(0.99, 10.0, 2000), 1e-9);
}

TEST(RlsNumerics, MillionSamplesWithLambdaOneStayFiniteSymmetricPositiveDefiniteAndExact) {
    const std::size_t order = 16, samples = 1'000'000;
    const double p0 = 1e4;
    const auto h = known::decayingResponse(order, 1, 31);
    Rls rls({.order = order, .forgettingFactor = 1.0, .initialInverseCovariance = p0});
    BatchLeastSquares batch(Eigen::Index(order), 1.0, p0);
    TappedDelayLine regressor(order);
    std::mt19937 rng(32);
    std::normal_distribution<double> normal;
    for (std::size_t n = 0; n < samples; ++n) {
        regressor.push(normal(rng));
        double d = 0.01 * normal(rng);
        for (std::size_t k = 0; k < order; ++k) d += h[k] * regressor.window()[k];
        rls.update(regressor.window(), d);
        batch.add(regressor.window(), d);
    }
    ASSERT_EQ(rls.status(), FilterStatus::running) << rls.message();
    const Eigen::MatrixXd P = rls.inverseCovariance();
    ASSERT_TRUE(P.allFinite());
    EXPECT_LE((P - P.transpose()).norm(), 1e-15 * P.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    // P must be the inverse of the accumulated normal matrix: about 1/n on the diagonal.
    const Eigen::MatrixXd exactP = batch.normalMatrix().inverse();
    const double gapP = (P - exactP).norm() / exactP.norm();
    const double gapW = (asEigen(rls.weights()) - batch.solution()).norm() / batch.solution().norm();
    RecordProperty("relative_gap_P", known::figure(gapP));
    RecordProperty("relative_gap_w", known::figure(gapW));
    EXPECT_LT(gapP, 1e-6);
    EXPECT_LT(gapW, 1e-8);
}

TEST(RlsNumerics, RefusesBadOptionsAndMismatchedRegressors) {
    EXPECT_THROW(Rls({.order = 0}), std::invalid_argument);
    EXPECT_THROW(Rls({.order = 3, .forgettingFactor = 1.5}), std::invalid_argument);
    EXPECT_THROW(Rls({.order = 3, .forgettingFactor = 0.0}), std::invalid_argument);
    EXPECT_THROW(Rls({.order = 3, .initialInverseCovariance = 0.0}), std::invalid_argument);
    Rls rls({.order = 3});
    const std::vector<double> two{1.0, 2.0};
    EXPECT_THROW(rls.update(two, 1.0), std::invalid_argument);
}
