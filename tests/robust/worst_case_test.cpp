#include "core/robust/worst_case.hpp"
#include "core/robust/frequency_response.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/robust/perturbation_realization.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

using cd = std::complex<double>;

// 1/(s + a) from w to g, a in [0.5, 1.5].
PulledOutParameters firstOrderLag() {
    auto model = [](const std::vector<double>& p) { return testing::lag(p, "w", "g"); };
    return pullOutParameters(model, {{"a", 1.0, 0.5, 1.5}});
}

// z = 1/(s + a) w + dT(w) with |dT| <= 0.3: both kinds of uncertainty, no controller.
UncertainSystem lagWithAdditiveUncertainty() {
    const PulledOutParameters lag = firstOrderLag();
    const lti::StateSpace M = lti::connect({lag.system, lti::sumblk("z = g + dT_in1"), lti::sumblk("dT_out1 = w")},
                                           {"a_in1", "dT_in1", "w"}, {"a_out1", "dT_out1", "z"});
    auto elements = lag.parameters;
    elements.push_back(complexBlock("dT", 1, 0.3));
    return UncertainSystem(M, elements);
}

TEST(RobustMargins, RealParameterMarginIsTheDistanceToInstability) {
    // x' = -a x is stable for a > 0: a = 1 - 0.5 delta keeps it up to |delta| = 2.
    const PulledOutParameters lag = firstOrderLag();
    const UncertainSystem u(lag.system, lag.parameters);
    const MuAnalysis rs = robustStability(u, {0.0, 0.1, 1.0, 10.0});
    EXPECT_NEAR(rs.peakUpper, 0.5, 1e-9);
    EXPECT_EQ(rs.peakUpperFrequency, 0.0);
    EXPECT_NEAR(rs.guaranteedMargin(), 2.0, 1e-8);
    EXPECT_NEAR(rs.peakLower, 0.5, 1e-9);
    // Covered by a complex scalar, the margin is the same here (the peak is real at omega = 0).
    EXPECT_NEAR(robustStability(u, {0.0, 1.0}, RealParameters::AsComplex).peakUpper, 0.5, 1e-9);
}

TEST(RobustMargins, PerformanceMuOfAnInputMultiplicativeLoopHasItsClosedForm) {
    // z = G (w + dT(0.5 w)), G = 1/(s + 1): N = [0 0.5; G G] and det(I - N diag(d1, dp)) = 0 needs
    // |G| r (1 + 0.5 r) = 1 for the smallest common size r, so mu = 1/r.
    const lti::StateSpace G = lti::tf({1.0}, {1.0, 1.0}, "up", "z");
    const lti::StateSpace M = lti::connect({G, lti::sumblk("up = w + dT_in1"),
                                            lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.5), {"w"}, {"dT_out1"})},
                                           {"dT_in1", "w"}, {"dT_out1", "z"});
    const UncertainSystem u(M, {complexBlock("dT", 1, 1.0)});
    const double w = 1.0, g = 1.0 / std::sqrt(2.0);
    const double r = -1.0 + std::sqrt(1.0 + 2.0 / g);  // 0.5 r^2 + r - 1/g = 0
    const MuAnalysis rp = robustPerformance(u, {w});
    EXPECT_NEAR(rp.peakUpper, 1.0 / r, 1e-6);
    EXPECT_NEAR(rp.peakLower, 1.0 / r, 1e-6);
}

TEST(RobustMargins, PerformanceChannelsArePaddedToSquare) {
    const UncertainSystem u = lagWithAdditiveUncertainty();
    lti::StateSpace M = u.lft();
    // Two performance outputs, one input: one zero input column is appended.
    M.C.conservativeResize(M.C.rows() + 1, Eigen::NoChange);
    M.C.row(M.C.rows() - 1).setOnes();
    M.D.conservativeResizeLike(Eigen::MatrixXd::Zero(M.D.rows() + 1, M.D.cols()));
    M.outputs.push_back("z2");
    const UncertainSystem wide(M, u.elements());
    EXPECT_EQ(wide.elements()[0].size, 1);
    const lti::StateSpace squared = squaredForPerformance(wide);
    EXPECT_EQ(squared.inputCount(), squared.outputCount());
    EXPECT_EQ(squared.inputCount(), 2 + 2);
    EXPECT_TRUE(squared.B.rightCols(1).isZero(0.0));
}

TEST(PerturbationRealization, AllPassInterpolatesWithTheSameNormEverywhere) {
    for (const cd c : {cd(0.3, 0.4), cd(-0.2, 0.1), cd(0.0, -0.7), cd(-0.5, 0.0), cd(0.6, 0.0)}) {
        const lti::StateSpace d = interpolatingAllPass(Eigen::MatrixXcd::Constant(1, 1, c), 2.0);
        EXPECT_LE(std::abs(FrequencyResponse(d).at(2.0)(0, 0) - c), 1e-12) << c;
        EXPECT_NEAR(hinfNorm(d).gain, std::abs(c), 1e-9) << c;
        EXPECT_TRUE(d.isStatic() || lti::isStable(d));
    }
    Eigen::VectorXcd u(3), v(2);
    u << cd(1, 2), cd(-0.5, 0.1), cd(0, 1);
    v << cd(0.3, -1), cd(2, 0.5);
    const Eigen::MatrixXcd rankOne = 0.1 * u * v.adjoint();
    const lti::StateSpace d = interpolatingAllPass(rankOne, 0.7);
    EXPECT_LE((FrequencyResponse(d).at(0.7) - rankOne).norm(), 1e-12 * rankOne.norm());
    EXPECT_NEAR(hinfNorm(d).gain, maxSingularValue(rankOne), 1e-8);
    EXPECT_THROW(interpolatingAllPass(Eigen::MatrixXcd::Identity(2, 2), 1.0), std::invalid_argument);
    EXPECT_THROW(interpolatingAllPass(Eigen::MatrixXcd::Constant(1, 1, cd(0, 1)), 0.0), std::invalid_argument);
}

TEST(WorstCase, RealParameterAtItsBoundAtZeroFrequency) {
    // max over a in [0.5, 1.5] and omega of |1/(j omega + a)| = 2 at a = 0.5, omega = 0.
    const PulledOutParameters lag = firstOrderLag();
    const UncertainSystem u(lag.system, lag.parameters);
    const WorstCase wc = worstCaseGain(u, {0.0, 0.3, 1.0, 3.0});
    EXPECT_EQ(wc.frequency, 0.0);
    EXPECT_NEAR(wc.predictedGain, 2.0, 2e-3 * 2.0);
    EXPECT_LE(wc.predictedGain, 2.0 * (1 + 1e-9));
    EXPECT_GE(wc.gainUpperBound, 2.0 * (1 - 1e-9));
    EXPECT_LE(wc.gainUpperBound, 2.0 * (1 + 2e-3));
    EXPECT_NEAR(std::get<double>(wc.perturbation.at("a")), 1.0 / wc.predictedGain, 1e-9);
    EXPECT_NEAR(wc.realizedGain, wc.predictedGain, 1e-9 * wc.predictedGain);
    EXPECT_FALSE(wc.destabilizing);
}

TEST(WorstCase, MixedUncertaintyGainIsRealisedByAnActualPlant) {
    // |1/(j w + a) + dT| is largest for a = 0.5 and dT aligned with it: 1/|j w + 0.5| + 0.3.
    const UncertainSystem u = lagWithAdditiveUncertainty();
    const std::vector<double> grid{0.05, 0.2, 1.0, 5.0};
    const WorstCase wc = worstCaseGain(u, grid);
    const double exact = 1.0 / std::abs(cd(0.5, 0.05)) + 0.3;
    EXPECT_EQ(wc.frequency, 0.05);
    // The mixed lower bound searches the reals on discrete levels: within 2 % here (measured 0.9 %).
    EXPECT_GE(wc.predictedGain, exact * (1 - 2e-2));
    EXPECT_LE(wc.predictedGain, exact * (1 + 1e-9));
    EXPECT_GE(wc.gainUpperBound, exact * (1 - 1e-9));
    EXPECT_NEAR(wc.realizedGain, wc.predictedGain, 1e-9 * wc.predictedGain);
    // The realised block is stable and inside the set; the plant is an actual member.
    const auto& dT = std::get<lti::StateSpace>(wc.perturbation.at("dT"));
    EXPECT_LE(dT.isStatic() ? maxSingularValue(dT.D.cast<cd>()) : hinfNorm(dT).gain, 0.3 * (1 + 1e-9));
    EXPECT_TRUE(lti::isStable(wc.closedLoop));
    EXPECT_EQ(wc.upperBounds.size(), grid.size());
}

TEST(WorstCase, UnstableNominalOrEmptyGridIsRefused) {
    const UncertainSystem u = lagWithAdditiveUncertainty();
    EXPECT_THROW(worstCaseGain(u, {}), std::invalid_argument);
    EXPECT_THROW(worstCaseGain(u, {-1.0}), std::invalid_argument);
    lti::StateSpace M = u.lft();
    M.A(0, 0) = 1.0;
    const UncertainSystem unstable(M, u.elements());
    EXPECT_THROW(worstCaseGain(unstable, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
