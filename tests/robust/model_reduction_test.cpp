#include "core/robust/model_reduction.hpp"
#include "core/robust/frequency_response.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/stability.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace avcosim::robust {
namespace {

lti::StateSpace difference(const lti::StateSpace& a, const lti::StateSpace& b) {
    lti::StateSpace minusB = b;
    minusB.C = -b.C;
    minusB.D = -b.D;
    return lti::parallel(a, minusB);
}

TEST(ModelReduction, FullOrderIsTheSameSystem) {
    std::mt19937 rng(11);
    lti::StateSpace G = testing::randomStable(8, 2, 3, rng, 0.2);
    G.inputs = {"a", "b"};
    G.outputs = {"x", "y", "z"};
    const ReducedModel r = balancedTruncation(G, 8);
    EXPECT_EQ(r.system.states(), 8);
    EXPECT_EQ(r.system.inputs, G.inputs);
    EXPECT_EQ(r.system.outputs, G.outputs);
    EXPECT_EQ(r.hankelSingularValues.size(), 8);
    EXPECT_EQ(r.errorBound, 0.0);
    const FrequencyResponse full(G), reduced(r.system);
    for (const double w : {0.0, 0.05, 0.3, 1.0, 4.0, 30.0})
        EXPECT_LE((full.at(w) - reduced.at(w)).norm(), 1e-9 * full.at(w).norm()) << "omega " << w;
}

TEST(ModelReduction, ErrorLiesBetweenTheHankelBounds) {
    std::mt19937 rng(5);
    const lti::StateSpace G = testing::randomStable(10, 2, 2, rng, 0.1);
    for (const int order : {1, 3, 6}) {
        const ReducedModel r = balancedTruncation(G, order);
        ASSERT_EQ(r.system.states(), order);
        EXPECT_TRUE(lti::isStable(r.system));
        const Eigen::VectorXd& hsv = r.hankelSingularValues;
        EXPECT_NEAR(r.errorBound, 2.0 * hsv.tail(10 - order).sum(), 1e-14 * r.errorBound);
        const double error = hinfNorm(difference(G, r.system)).gain;
        EXPECT_LE(error, r.errorBound * (1 + 1e-9)) << "order " << order;
        EXPECT_GE(error, hsv(order) * (1 - 1e-9)) << "order " << order;
    }
    EXPECT_TRUE(std::is_sorted(balancedTruncation(G, 2).hankelSingularValues.reverse().begin(),
                               balancedTruncation(G, 2).hankelSingularValues.reverse().end()));
}

TEST(ModelReduction, UnstablePartIsKept) {
    std::mt19937 rng(8);
    const lti::StateSpace stable = testing::randomStable(6, 1, 1, rng, 0.3);
    lti::StateSpace G = stable;
    // Two unstable modes added in parallel: 1/(s - 0.5) and 2/(s - 2).
    G.A.conservativeResizeLike(Eigen::MatrixXd::Zero(8, 8));
    G.A(6, 6) = 0.5;
    G.A(7, 7) = 2.0;
    G.B.conservativeResizeLike(Eigen::MatrixXd::Ones(8, 1));
    G.C.conservativeResizeLike(Eigen::MatrixXd::Constant(1, 8, 2.0));
    G.C(0, 6) = 1.0;
    const ReducedModel r = balancedTruncation(G, 4);
    EXPECT_EQ(r.unstableStates, 2);
    EXPECT_EQ(r.system.states(), 4);
    Eigen::VectorXcd poles = lti::poles(r.system);
    std::vector<double> unstable;
    for (const auto& p : poles)
        if (p.real() > 0) unstable.push_back(p.real());
    std::sort(unstable.begin(), unstable.end());
    ASSERT_EQ(unstable.size(), 2u);
    EXPECT_NEAR(unstable[0], 0.5, 1e-10);
    EXPECT_NEAR(unstable[1], 2.0, 1e-10);
    EXPECT_LE(linfNorm(difference(G, r.system)).gain, r.errorBound * (1 + 1e-9));
    EXPECT_THROW(balancedTruncation(G, 1), std::invalid_argument);
}

TEST(ModelReduction, BadRequestsAreRefused) {
    const lti::StateSpace G = testing::secondOrder(1.0, 0.3);
    EXPECT_THROW(balancedTruncation(G, 3), std::invalid_argument);
    EXPECT_THROW(balancedTruncation(G, -1), std::invalid_argument);
    const lti::StateSpace integrator = testing::makeSystem(Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                                           Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(balancedTruncation(integrator, 1), std::invalid_argument);
    EXPECT_EQ(reduceOrder(G, 1).states(), 1);
}

}  // namespace
}  // namespace avcosim::robust
