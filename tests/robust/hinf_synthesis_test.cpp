#include "core/robust/frequency_response.hpp"
#include "core/robust/hinf_synthesis.hpp"
#include "core/robust/state_balancing.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/lti/stability.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

// The scalar plant x' = a x + w1 + u, z = [x; u], y = x + w2 satisfies the normalising
// assumptions of Doyle-Glover-Khargonekar-Francis (D12'C1 = 0, B1 D21' = 0, D12'D12 = 1,
// D21 D21' = 1, D11 = 0), so gamma is achievable iff the two (identical) Riccati equations
// 2 a X + (1/gamma^2 - 1) X^2 + 1 = 0 have a stabilizing solution X >= 0 with X^2 < gamma^2.
lti::StateSpace scalarStandardProblem(double a) {
    Eigen::MatrixXd A(1, 1), B(1, 3), C(3, 1), D = Eigen::MatrixXd::Zero(3, 3);
    A << a;
    B << 1, 0, 1;
    C << 1, 0, 1;
    D(1, 2) = 1;  // z2 = u
    D(2, 1) = 1;  // y = x + w2
    auto P = testing::makeSystem(A, B, C, D);
    P.inputs = {"w1", "w2", "u"};
    P.outputs = {"z1", "z2", "y"};
    return P;
}

bool achievableByRiccati(double a, double gamma) {
    const double c = 1.0 - 1.0 / (gamma * gamma);
    if (a * a + c < 0.0) return false;
    const double root = std::sqrt(a * a + c);
    if (root <= a) return false;           // no stabilizing solution with X >= 0
    const double X = 1.0 / (root - a);     // = (a + root) / c, written without the c = 0 singularity
    return X < gamma;
}

// With X = gamma the Riccati equation gives gamma^2 - 2 a gamma - 2 = 0, hence this closed form.
double optimalGamma(double a) { return a + std::sqrt(a * a + 2.0); }

// Runs the synthesis and expects std::invalid_argument whose message mentions `what`.
void expectRejectionMentioning(const lti::StateSpace& P, const std::string& what) {
    try {
        hinfSynthesis(P, 1, 1);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

class ScalarStandardProblem : public ::testing::TestWithParam<double> {};

TEST_P(ScalarStandardProblem, FindsTheOptimalGammaAndAVerifiedController) {
    const double a = GetParam();
    const double optimal = optimalGamma(a);
    HinfOptions options;
    options.relativeGammaTolerance = 1e-4;
    const HinfResult r = hinfSynthesis(scalarStandardProblem(a), 1, 1, options);
    // No controller beats the optimum; the bisection stops within its tolerance above it.
    EXPECT_GE(r.gamma, optimal * (1 - 1e-9));
    EXPECT_LE(r.gamma, optimal * (1 + 2e-4));
    EXPECT_GE(r.closedLoopNormAb13dd, optimal * (1 - 1e-6));
    EXPECT_LE(r.closedLoopNormAb13dd, r.gamma * (1 + 1e-6));
    EXPECT_NEAR(r.closedLoopNormSweep / r.closedLoopNormAb13dd, 1.0, 1e-6);
    EXPECT_TRUE(lti::isStable(r.closedLoop));
    EXPECT_EQ(r.controller.inputs, std::vector<std::string>{"y"});
    EXPECT_EQ(r.controller.outputs, std::vector<std::string>{"u"});
    EXPECT_EQ(r.closedLoop.inputs, (std::vector<std::string>{"w1", "w2"}));
    EXPECT_TRUE(r.regularization.empty());
    EXPECT_GT(r.iterations, 5);
}

// a = 1: unstable plant, optimum 1 + sqrt(3); a = -1: stable plant, optimum sqrt(3) - 1.
INSTANTIATE_TEST_SUITE_P(UnstableAndStable, ScalarStandardProblem, ::testing::Values(1.0, -1.0, 0.3));

TEST(HinfSynthesis, ClosedFormOptimumAgreesWithTheRiccatiConditions) {
    for (const double a : {1.0, -1.0, 0.3}) {
        EXPECT_FALSE(achievableByRiccati(a, optimalGamma(a) * (1 - 1e-6))) << a;
        EXPECT_TRUE(achievableByRiccati(a, optimalGamma(a) * (1 + 1e-6))) << a;
    }
    EXPECT_NEAR(optimalGamma(1.0), 1.0 + std::sqrt(3.0), 1e-15);
}

TEST(HinfSynthesis, RankDeficientD12IsAClearErrorOrARegularisation) {
    auto P = scalarStandardProblem(1.0);
    P.D(1, 2) = 0.0;  // the control no longer appears in any error
    expectRejectionMentioning(P, "D12");
    HinfOptions options;
    options.regularization = 1e-2;
    const HinfResult r = hinfSynthesis(P, 1, 1, options);
    EXPECT_NE(r.regularization.find("D12"), std::string::npos);
    EXPECT_EQ(r.closedLoop.outputs.back(), "regularization_error1");
    EXPECT_TRUE(lti::isStable(r.closedLoop));
    EXPECT_LE(r.closedLoopNormAb13dd, r.gamma * (1 + 1e-6));
}

TEST(HinfSynthesis, RankDeficientD21IsAClearError) {
    auto P = scalarStandardProblem(1.0);
    P.D(2, 1) = 0.0;  // noise-free measurement
    expectRejectionMentioning(P, "D21");
    HinfOptions options;
    options.regularization = 1e-3;
    const HinfResult r = hinfSynthesis(P, 1, 1, options);
    EXPECT_NE(r.regularization.find("D21"), std::string::npos);
    EXPECT_EQ(r.closedLoop.inputs, (std::vector<std::string>{"w1", "w2", "regularization_noise1"}));
}

TEST(HinfSynthesis, ModeOnTheAxisHiddenFromTheErrorsIsNamed) {
    // An integrator that no error sees: [A - jwI, B2; C1, D12] loses column rank at w = 0.
    auto P = scalarStandardProblem(0.0);
    P.C(0, 0) = 0.0;
    expectRejectionMentioning(P, "imaginary axis");
}

// The same problem with its state scaled by 1e12 (x' = 1e12 x): an input-output equivalent plant
// whose system matrix spans 24 decades. The optimum must not move.
TEST(HinfSynthesis, BadlyScaledStatesGiveTheSameOptimum) {
    const double a = 1.0;
    lti::StateSpace P = scalarStandardProblem(a);
    const double scaling = 1e12;
    P.B *= scaling;
    P.C /= scaling;
    HinfOptions options;
    options.relativeGammaTolerance = 1e-6;
    const HinfResult r = hinfSynthesis(P, 1, 1, options);
    EXPECT_NEAR(r.gamma, optimalGamma(a), 1e-4 * optimalGamma(a));
    EXPECT_LE(r.closedLoopNormAb13dd, r.gamma * (1 + 1e-6));
}

TEST(BalancedStates, KeepsTheResponseAndEvensTheScales) {
    lti::StateSpace P = scalarStandardProblem(1.0);
    P.B *= 1e6;
    P.C /= 1e6;
    const lti::StateSpace balanced = balancedStates(P);
    for (const double w : {0.0, 0.3, 5.0}) {
        const Eigen::MatrixXcd before = FrequencyResponse(P).at(w), after = FrequencyResponse(balanced).at(w);
        EXPECT_LT((before - after).norm(), 1e-12 * before.norm()) << "omega " << w;
    }
    const auto spread = [](const lti::StateSpace& s) {
        const double b = s.B.cwiseAbs().maxCoeff(), c = s.C.cwiseAbs().maxCoeff();
        return std::max(b, c) / std::min(b, c);
    };
    EXPECT_LT(spread(balanced), 1e-3 * spread(P));
    lti::StateSpace broken = P;
    broken.A(0, 0) = NAN;
    EXPECT_THROW(balancedStates(broken), std::invalid_argument);
}

TEST(HinfSynthesis, BadPartitionIsRejected) {
    const auto P = scalarStandardProblem(1.0);
    EXPECT_THROW(hinfSynthesis(P, 0, 1), std::invalid_argument);
    EXPECT_THROW(hinfSynthesis(P, 1, 3), std::invalid_argument);
    EXPECT_THROW(hinfSynthesis(P, 3, 1), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
