#include "core/robust/full_d_scaling_fit.hpp"

#include "core/lti/frequency_response.hpp"
#include "core/lti/stability.hpp"
#include "tests/robust/bit_identical.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

double sigmaMax(const MatrixXcd& A) { return Eigen::JacobiSVD<MatrixXcd>(A).singularValues()(0); }

std::vector<double> grid() {
    std::vector<double> w;
    for (int i = 0; i < 30; ++i) w.push_back(0.01 * std::pow(1e4, i / 29.0));
    return w;
}

// N_k = T0^-1 A_k T0 on a 2 x 2 block (rows 0 and 1 of 3), A_k of norm at most 0.8: the constant
// mixing T0 brings the peak to 0.8, while the conditioning of T0 puts sigma_max(N_k) well above.
std::vector<MatrixXcd> similarToSmallMatrices(const std::vector<double>& w) {
    MatrixXd T0 = MatrixXd::Identity(3, 3);
    T0.topLeftCorner(2, 2) << 3.0, 1.0, 0.5, 1.0;
    std::vector<MatrixXcd> N;
    for (double f : w) {
        MatrixXcd A = MatrixXcd::Zero(3, 3);
        A(0, 0) = 0.8 * std::polar(1.0, std::atan(f));
        A(1, 1) = 0.6;
        A(2, 2) = 0.3;
        A(0, 2) = 0.2;
        A(2, 1) = 0.1 * cd(0.0, 1.0);
        N.push_back(T0.inverse().cast<cd>() * A * T0.cast<cd>());
    }
    return N;
}

TEST(FullDScalingFit, AConstantMixingIsFoundThatUndoesASimilarity) {
    const std::vector<double> w = grid();
    const std::vector<MatrixXcd> N = similarToSmallMatrices(w);
    const FullDScaling fit = fitFullDScaling(N, w, {{0, 2}}, {});
    EXPECT_GT(fit.peakBefore, 1.3);  // 1.37
    // sigma_max of A_k is at least 0.8 (its (0,0) entry): no mixing does better, and this one
    // comes within 2 %.
    EXPECT_LT(fit.peak, 0.8 * 1.02);
    EXPECT_GE(fit.peak, 0.8 * (1.0 - 1e-6));
    ASSERT_EQ(fit.factors.size(), 1u);
    EXPECT_EQ(fit.factors[0].states(), 0);
}

TEST(FullDScalingFit, TheReturnedSystemsAreStableInversesAndGiveTheReportedPeak) {
    const std::vector<double> w = grid();
    const std::vector<MatrixXcd> N = similarToSmallMatrices(w);
    const FullDScaling fit = fitFullDScaling(N, w, {{0, 2}}, {0.1, 10.0});
    ASSERT_EQ(fit.factors.size(), 1u);
    EXPECT_EQ(fit.factors[0].states(), 4);
    EXPECT_TRUE(lti::isStable(fit.factors[0]));
    EXPECT_TRUE(lti::isStable(fit.inverses[0]));
    double peak = 0.0;
    for (std::size_t k = 0; k < w.size(); ++k) {
        const MatrixXcd Tb = lti::freqResponse(fit.factors[0], w[k]);
        EXPECT_LT((Tb * lti::freqResponse(fit.inverses[0], w[k]) - MatrixXcd::Identity(2, 2)).norm(), 1e-9);
        MatrixXcd T = MatrixXcd::Identity(3, 3);
        T.topLeftCorner(2, 2) = Tb;
        peak = std::max(peak, sigmaMax(T * N[k] * T.inverse()));
    }
    EXPECT_NEAR(peak, fit.peak, 1e-9 * peak);
    EXPECT_LT(fit.peak, 0.8 * 1.02);
}

FullDScaling fitOnThreads(std::size_t threads) {
    const testing::ThreadCount count(threads);
    const std::vector<double> w = grid();
    return fitFullDScaling(similarToSmallMatrices(w), w, {{0, 2}}, {0.1, 10.0});
}

TEST(FullDScalingFit, TheFitIsBitIdenticalOnOneAndThreeThreads) {
    const FullDScaling one = fitOnThreads(1), three = fitOnThreads(3);
    EXPECT_TRUE(testing::sameBits(one.peak, three.peak)) << one.peak << " / " << three.peak;
    ASSERT_EQ(one.factors.size(), three.factors.size());
    for (std::size_t b = 0; b < one.factors.size(); ++b) {
        EXPECT_TRUE(testing::sameBits(one.factors[b], three.factors[b]));
        EXPECT_TRUE(testing::sameBits(one.inverses[b], three.inverses[b]));
    }
}

TEST(FullDScalingFit, NoBlocksLeaveThePeak) {
    const std::vector<double> w = grid();
    const std::vector<MatrixXcd> N = similarToSmallMatrices(w);
    const FullDScaling fit = fitFullDScaling(N, w, {}, {1.0});
    EXPECT_TRUE(fit.factors.empty());
    EXPECT_EQ(fit.peak, fit.peakBefore);
}

TEST(FullDScalingFit, BadInputIsRefused) {
    const MatrixXcd I = MatrixXcd::Identity(3, 3);
    EXPECT_THROW(fitFullDScaling({}, {}, {{0, 2}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({I}, {1.0, 2.0}, {{0, 2}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({I}, {0.0}, {{0, 2}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({MatrixXcd::Identity(3, 2)}, {1.0}, {{0, 2}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({I}, {1.0}, {{2, 2}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({I}, {1.0}, {{0, 2}, {1, 1}}, {}), std::invalid_argument);
    EXPECT_THROW(fitFullDScaling({I}, {1.0}, {{0, 2}}, {-1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
