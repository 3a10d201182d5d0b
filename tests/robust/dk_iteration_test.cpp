#include "core/robust/dk_iteration.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace avcosim::robust {
namespace {

// A small disturbance-rejection problem: G = 1/(s + a), a in [0.5, 1.5], an input-multiplicative
// dynamic uncertainty weighted by 0.5 (s + 1)/(s + 10), performance WP (y + d) with integral-like
// weight, control weight 0.1, measurement noise 0.01. Inputs [d, n, u], outputs [e1, e2, ym].
UncertainSystem smallPlant(const ParametricModel& model = [](const std::vector<double>& p) { return testing::lag(p, "up", "g"); }) {
    const PulledOutParameters G = pullOutParameters(model, {{"a", 1.0, 0.5, 1.5}});
    const std::vector<lti::StateSpace> blocks{
        G.system,
        lti::sumblk("up = u + dT_in1"),
        lti::tf({0.5, 0.5}, {1.0, 10.0}, "u", "dT_out1"),
        lti::sumblk("y = g + d"),
        lti::tf({0.4, 0.8}, {1.0, 0.02}, "y", "e1"),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.1), {"u"}, {"e2"}),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.01), {"n"}, {"nu"}),
        lti::sumblk("ym = y + nu"),
    };
    // The parameter's channels (a_in1, a_out1, ... one pair per time it enters) come first.
    std::vector<std::string> inputs, outputs;
    for (const auto& name : G.system.inputs)
        if (name != "up") inputs.push_back(name);
    for (const auto& name : G.system.outputs)
        if (name != "g") outputs.push_back(name);
    inputs.insert(inputs.end(), {"dT_in1", "d", "n", "u"});
    outputs.insert(outputs.end(), {"dT_out1", "e1", "e2", "ym"});
    const lti::StateSpace M = lti::connect(blocks, inputs, outputs);
    auto elements = G.parameters;
    elements.push_back(complexBlock("dT", 1, 1.0));
    return UncertainSystem(M, elements);
}

DkOptions smallOptions() {
    DkOptions o;
    o.frequencies = lti::logspace(-2, 3, 40);
    o.maxIterations = 3;
    o.maxScalingOrder = 2;
    return o;
}

TEST(DkIteration, NeverWorseThanTheFirstHinfControllerAndEveryStepStable) {
    const UncertainSystem P = smallPlant();
    const DkOptions options = smallOptions();
    const DkResult dk = dkIteration(P, 1, 1, options);
    ASSERT_GE(dk.log.size(), 2u);
    EXPECT_LE(dk.mu, dk.log.front().muPeak);
    EXPECT_FALSE(dk.stopReason.empty());
    for (const auto& entry : dk.log) {
        EXPECT_TRUE(entry.closedLoopStable) << "iteration " << entry.iteration;
        EXPECT_GT(entry.gamma, 0.0);
        // The mixed bound (real parameter kept real) never exceeds the complex cover's.
        EXPECT_LE(entry.mixedMuPeak, entry.muPeak * (1 + 1e-6)) << "iteration " << entry.iteration;
        if (entry.iteration > 0) {
            ASSERT_EQ(entry.scalingOrders.size(), 2u);
            // Each D-scale fitted within 0.1 decade over the grid (the tolerance is 0.05; order 2 may stop short).
            EXPECT_LT(entry.scalingFitError, 0.1) << "iteration " << entry.iteration;
            EXPECT_EQ(entry.controllerOrder, P.lft().states() + 2 * (entry.scalingOrders[0] + entry.scalingOrders[1]));
        }
    }
    // The figures are recomputed independently from the returned controller.
    const UncertainSystem closed = P.closeLoop(dk.controller, 1, 1);
    EXPECT_TRUE(lti::isStable(closed.lft()));
    const MuAnalysis check = robustPerformance(closed, options.frequencies, RealParameters::AsComplex, true);
    EXPECT_NEAR(check.peakUpper, dk.mu, 1e-9 * dk.mu);
    EXPECT_LE(check.peakLower, check.peakUpper * (1 + 1e-6));
    const MuAnalysis mixed = robustPerformance(P.closeLoop(dk.bestMixedController, 1, 1), options.frequencies);
    EXPECT_NEAR(mixed.peakUpper, dk.bestMixedMu, 1e-9 * dk.bestMixedMu);
    // Robust stability is proven on the grid (mixed mu < 1), so sampled plants must be stable.
    const double stabilityMu = robustStability(P.closeLoop(dk.bestMixedController, 1, 1), options.frequencies).peakUpper;
    ASSERT_LT(stabilityMu, 1.0);
    for (const auto& plant : P.sample(4, 50)) {
        EXPECT_TRUE(lti::isStable(lti::lowerLft(plant, dk.bestMixedController, 1, 1)));
    }
}

TEST(DkIteration, DScalingImprovesMuOnThisProblem) {
    const DkResult dk = dkIteration(smallPlant(), 1, 1, smallOptions());
    // Measured: the first D-K step lowers peak complex mu of the H-infinity design.
    EXPECT_LT(dk.mu, dk.log.front().muPeak * 0.999);
    EXPECT_GT(dk.bestIteration, 0);
    for (const auto& e : dk.log)
        std::printf("iteration %d: mu %.4f (mixed %.4f) gamma %.4f order %d fit %.3f, %.2f s\n", e.iteration, e.muPeak,
                    e.mixedMuPeak, e.gamma, e.controllerOrder, e.scalingFitError, e.seconds);
}

// Weighted towards mixed mu, the iteration's best mixed mu is no worse than its first controller's,
// and the reported figure is the mixed mu recomputed for the returned controller.
TEST(DkIteration, WeightedTowardsMixedMuNeverWorseInMixedMu) {
    const UncertainSystem plant = smallPlant();
    DkOptions options = smallOptions();
    options.method = DkMethod::WeightedTowardsMixedMu;
    const DkResult dk = dkIteration(plant, 1, 1, options);
    ASSERT_GE(dk.log.size(), 2u);
    EXPECT_LE(dk.bestMixedMu, dk.log.front().mixedMuPeak);
    const UncertainSystem closed = plant.closeLoop(dk.bestMixedController, 1, 1);
    ASSERT_TRUE(lti::isStable(closed.lft()));
    const MuAnalysis mixed = robustPerformance(closed, options.frequencies, RealParameters::AsReal, false);
    EXPECT_NEAR(mixed.peakUpper, dk.bestMixedMu, 1e-9 * dk.bestMixedMu);
    for (const auto& entry : dk.log) {
        if (entry.iteration == 0) continue;
        EXPECT_EQ(entry.scalingOrders.size(), 3u) << "two D fits and the mixed-mu weight";
    }
}

// D-G-K: every step stabilises the plant, the best mixed mu is no worse than the H-infinity
// controller's and is the mixed mu recomputed for the returned controller, and the first D-G step
// lowers mixed mu on this problem (measured: 0.70 -> 0.59).
TEST(DkIteration, DgkLowersMixedMuAndReportsItsOwnFigure) {
    const UncertainSystem plant = smallPlant();
    DkOptions options = smallOptions();
    options.method = DkMethod::MixedMuDG;
    const DkResult dk = dkIteration(plant, 1, 1, options);
    ASSERT_GE(dk.log.size(), 2u) << dk.stopReason;
    for (const auto& e : dk.log) {
        EXPECT_TRUE(e.closedLoopStable);
        std::printf("D-G-K iteration %d: mixed %.4f (complex %.4f) gamma %.4f order %d fit %.3f, %.2f s\n", e.iteration,
                    e.mixedMuPeak, e.muPeak, e.gamma, e.controllerOrder, e.scalingFitError, e.seconds);
    }
    EXPECT_LT(dk.log[1].mixedMuPeak, dk.log[0].mixedMuPeak);
    EXPECT_LE(dk.bestMixedMu, dk.log.front().mixedMuPeak);
    const UncertainSystem closed = plant.closeLoop(dk.bestMixedController, 1, 1);
    ASSERT_TRUE(lti::isStable(closed.lft()));
    const MuAnalysis mixed = robustPerformance(closed, options.frequencies, RealParameters::AsReal, false);
    EXPECT_NEAR(mixed.peakUpper, dk.bestMixedMu, 1e-9 * dk.bestMixedMu);
}

// The small problem with G = 1/(s + a)^2: a enters twice, a repeated scalar of size 2.
UncertainSystem repeatedParameterPlant() {
    return smallPlant([](const std::vector<double>& p) {
        lti::StateSpace g = testing::makeSystem((Eigen::MatrixXd(2, 2) << -p[0], 0.0, 1.0, -p[0]).finished(),
                                                (Eigen::MatrixXd(2, 1) << 1.0, 0.0).finished(),
                                                (Eigen::MatrixXd(1, 2) << 0.0, 1.0).finished(), Eigen::MatrixXd::Zero(1, 1));
        g.inputs = {"up"};
        g.outputs = {"g"};
        return g;
    });
}

// D-K with full D on the repeated scalar: every step stabilises the plant, the reported mu is
// the full-D bound recomputed for the returned controller, it improves on the first step (1.444
// to 1.079), and it ends below where D-K with independent scalars leaves that bound (1.083: a
// small gap, as this problem's mu is set mostly by its complex block, mixed mu 1.079).
TEST(DkIteration, FullDOnARepeatedScalarLowersItsBound) {
    const UncertainSystem plant = repeatedParameterPlant();
    ASSERT_EQ(plant.blockStructure().front().size, 2);
    DkOptions options = smallOptions();
    options.method = DkMethod::ComplexMuRepeatedScalars;
    const DkResult dk = dkIteration(plant, 1, 1, options);
    ASSERT_GE(dk.log.size(), 2u) << dk.stopReason;
    for (const auto& e : dk.log) {
        EXPECT_TRUE(e.closedLoopStable);
        std::printf("full-D DK iteration %d: complex (full D) %.4f mixed %.4f gamma %.4f order %d, %.2f s\n", e.iteration,
                    e.muPeak, e.mixedMuPeak, e.gamma, e.controllerOrder, e.seconds);
    }
    const auto fullD = [&](const lti::StateSpace& K) {
        const UncertainSystem closed = plant.closeLoop(K, 1, 1);
        return robustPerformanceFullScalings(closed, robustPerformance(closed, options.frequencies, RealParameters::AsComplex, false),
                                             RealParameters::AsComplex)
            .upper;
    };
    EXPECT_NEAR(fullD(dk.controller), dk.mu, 1e-9 * dk.mu);
    EXPECT_LT(dk.mu, dk.log.front().muPeak);
    DkOptions diagonal = smallOptions();
    const double independentScalars = fullD(dkIteration(plant, 1, 1, diagonal).controller);
    std::printf("full D of the diagonal-D design: %.4f\n", independentScalars);
    EXPECT_LT(dk.mu, independentScalars);
}

TEST(DkIteration, InconsistentOptionsAreRefused) {
    DkOptions o = smallOptions();
    o.frequencies.clear();
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
    o = smallOptions();
    o.maxIterations = -1;
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
    o = smallOptions();
    o.method = DkMethod::MixedMuDG;
    o.evaluateMixedMu = false;
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
    o = smallOptions();
    o.gScalingOrder = 0;
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
    o = smallOptions();
    o.fullScalingPoles = -1;
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
    o = smallOptions();
    std::swap(o.frequencies.front(), o.frequencies.back());
    EXPECT_THROW(dkIteration(smallPlant(), 1, 1, o), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
