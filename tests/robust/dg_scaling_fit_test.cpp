#include "core/robust/dg_scaling_fit.hpp"

#include "core/lti/frequency_response.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"
#include "tests/robust/bit_identical.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <random>

namespace avcosim::robust {
namespace {

// A stable 3x3 system with lightly damped modes, seen at 60 frequencies, plus j a(w) on the two
// real rows (row 2 is a complex scalar): a real delta cannot cancel a purely imaginary term, so
// mixed mu stays near the system's own while complex mu grows with a.
struct Sampled {
    std::vector<double> frequencies = lti::logspace(-1, 1, 60);
    std::vector<Eigen::MatrixXcd> N;
    std::vector<bool> real{true, true, false};
    BlockStructure structure{{BlockKind::RepeatedReal, 1}, {BlockKind::RepeatedReal, 1}, {BlockKind::ComplexFull, 1}};
};

Sampled sampled() {
    std::mt19937 random(11);
    std::normal_distribution<double> normal;
    lti::StateSpace M;
    M.A = Eigen::MatrixXd::Zero(4, 4);
    M.A << -0.05, 1.0, 0.0, 0.0, -1.0, -0.05, 0.0, 0.0, 0.0, 0.0, -0.1, 3.0, 0.0, 0.0, -3.0, -0.1;
    M.B = Eigen::MatrixXd::NullaryExpr(4, 3, [&] { return 0.3 * normal(random); });
    M.C = Eigen::MatrixXd::NullaryExpr(3, 4, [&] { return 0.3 * normal(random); });
    M.D = Eigen::MatrixXd::NullaryExpr(3, 3, [&] { return 0.1 * normal(random); });
    Sampled s;
    lti::StateSpace a;
    a.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
    a.B = Eigen::MatrixXd::Ones(1, 1);
    a.C = Eigen::MatrixXd::Constant(1, 1, 4.0);
    a.D = Eigen::MatrixXd::Zero(1, 1);
    for (double w : s.frequencies) {
        Eigen::MatrixXcd n = lti::freqResponse(M, w);
        const double imaginary = std::abs(lti::freqResponse(a, w)(0, 0).imag());
        n(0, 0) += std::complex<double>(0.0, imaginary);
        n(1, 1) -= std::complex<double>(0.0, imaginary);
        s.N.push_back(n);
    }
    return s;
}

double peakOf(const Sampled& s, const DgScaling& g, bool withD) {
    double peak = 0.0;
    for (std::size_t k = 0; k < s.N.size(); ++k) {
        Eigen::VectorXd gk = Eigen::VectorXd::Zero(3);
        for (int i = 0; i < 2; ++i) gk(i) = gOf(g.h[std::size_t(i)], s.frequencies[k]);
        Eigen::VectorXd d = Eigen::VectorXd::Ones(3);
        if (withD) d = g.dFactors[k];
        peak = std::max(peak, dgScaledNorm(d.asDiagonal() * s.N[k] * d.cwiseInverse().asDiagonal(), gk));
    }
    return peak;
}

// The scaled norm proves mixed mu below 1 where it is below 1 (it is a test at level 1, not a
// bound at other levels). With N normalised by 1.25 times the AB13MD peak, such scalings exist at
// every frequency, and the smooth D and G must find them where D alone cannot (measured: 0.91;
// at 1.1 times it is 1.02, not proven: the smooth family falls short of AB13MD's pointwise
// scalings); normalised by 0.9 times the largest lower bound, mu exceeds 1 at that frequency and no G may claim otherwise. The
// reported peak is the norm recomputed from the returned systems.
TEST(DgScalingFit, ProvesWhatAB13MDProvesAndNeverBeatsTheLowerBound) {
    Sampled s = sampled();
    double upper = 0.0, lower = 0.0;
    std::size_t worst = 0;
    for (std::size_t k = 0; k < s.N.size(); ++k) {
        upper = std::max(upper, muUpperBound(s.N[k], s.structure).bound);
        const double l = muLowerBound(s.N[k], s.structure).bound;
        if (l > lower) lower = l, worst = k;
    }
    const std::vector<Eigen::MatrixXcd> original = s.N;
    for (std::size_t k = 0; k < s.N.size(); ++k) s.N[k] = original[k] / (1.25 * upper);
    const DgScaling proving = fitDgScaling(s.N, s.frequencies, s.real, 6, {0, 1, 2});
    std::printf("AB13MD peak %.4f, lower %.4f; at 1.25 x AB13MD: without G %.4f, with G %.4f\n", upper, lower,
                proving.peakWithoutG, proving.peak);
    EXPECT_GT(proving.peakWithoutG, 1.0);
    EXPECT_LT(proving.peak, 1.0);
    EXPECT_NEAR(peakOf(s, proving, true), proving.peak, 1e-9 * proving.peak);
    EXPECT_TRUE(proving.h[2].states() == 0);

    for (std::size_t k = 0; k < s.N.size(); ++k) s.N[k] = original[k] / (0.9 * lower);
    const DgScaling refuted = fitDgScaling(s.N, s.frequencies, s.real, 6, {0, 1, 2});
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3);
    for (int i = 0; i < 2; ++i) g(i) = gOf(refuted.h[std::size_t(i)], s.frequencies[worst]);
    const Eigen::VectorXd d = refuted.dFactors[worst];
    EXPECT_GE(dgScaledNorm(d.asDiagonal() * s.N[worst] * d.cwiseInverse().asDiagonal(), g), 1.0);
}

// With D groups, D moves too: the reported peak is the bound with the returned D factors, and it
// is no worse than with G alone.
TEST(DgScalingFit, AdjustsDWhenAsked) {
    const Sampled s = sampled();
    const DgScaling gOnly = fitDgScaling(s.N, s.frequencies, s.real, 6);
    const DgScaling joint = fitDgScaling(s.N, s.frequencies, s.real, 6, {0, 1, 2});
    std::printf("peak with G %.4f, with D and G %.4f\n", gOnly.peak, joint.peak);
    EXPECT_LE(joint.peak, gOnly.peak * (1 + 1e-3));
    EXPECT_NEAR(peakOf(s, joint, true), joint.peak, 1e-9 * joint.peak);
    ASSERT_EQ(joint.dFactors.size(), s.N.size());
    double spread = 0.0;
    for (const auto& d : joint.dFactors) spread = std::max(spread, (d.array().log().abs()).maxCoeff());
    EXPECT_GT(spread, 1e-3);
}

DgScaling fitOnThreads(const Sampled& s, std::size_t threads) {
    const testing::ThreadCount count(threads);
    return fitDgScaling(s.N, s.frequencies, s.real, 6, {0, 1, 2});
}

TEST(DgScalingFit, TheFitIsBitIdenticalOnOneAndThreeThreads) {
    const Sampled s = sampled();
    const DgScaling one = fitOnThreads(s, 1), three = fitOnThreads(s, 3);
    EXPECT_TRUE(testing::sameBits(one.peak, three.peak)) << one.peak << " / " << three.peak;
    ASSERT_EQ(one.h.size(), three.h.size());
    for (std::size_t i = 0; i < one.h.size(); ++i) EXPECT_TRUE(testing::sameBits(one.h[i], three.h[i])) << "G " << i;
    ASSERT_EQ(one.dFactors.size(), three.dFactors.size());
    for (std::size_t k = 0; k < one.dFactors.size(); ++k)
        EXPECT_TRUE(testing::sameBits(one.dFactors[k], three.dFactors[k])) << "D at frequency " << k;
}

TEST(DgScalingFit, RefusesBadInput) {
    const Sampled s = sampled();
    EXPECT_THROW(fitDgScaling({}, {}, s.real, 4), std::invalid_argument);
    EXPECT_THROW(fitDgScaling(s.N, {1.0}, s.real, 4), std::invalid_argument);
    EXPECT_THROW(fitDgScaling(s.N, s.frequencies, s.real, 0), std::invalid_argument);
    EXPECT_THROW(fitDgScaling(s.N, s.frequencies, {true, true, false, true}, 4), std::invalid_argument);
    EXPECT_THROW(fitDgScaling(s.N, s.frequencies, s.real, 4, {0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
