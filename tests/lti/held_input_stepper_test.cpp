#include "core/lti/held_input_stepper.hpp"
#include "core/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::lti {
namespace {

TEST(HeldInputStepper, ContinuousOscillatorFollowsTheExactStepResponse) {
    // 1 / (s^2 + 4): a unit step gives y(t) = (1 - cos 2t) / 4, exact for a held input.
    HeldInputStepper stepper(tf({1}, {1, 0, 4}));
    const Eigen::VectorXd step = Eigen::VectorXd::Ones(1);
    Eigen::VectorXd y(1);
    const double h = 0.05;
    stepper.prepare(h);
    for (int k = 1; k <= 200; ++k) {
        stepper.advance(step);
        stepper.output(step, y);
        ASSERT_NEAR(y(0), (1.0 - std::cos(2.0 * k * h)) / 4.0, 1e-13) << "k = " << k;
    }
}

TEST(HeldInputStepper, DiscreteStepsOfSeveralSamplesEqualSingleSamples) {
    const StateSpace sys = tf({1, 0.3}, {1, -1.2, 0.5}, {}, {}, 0.1);
    HeldInputStepper single(sys), triple(sys);
    single.prepare(0.1);
    triple.prepare(0.3);
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, -2.0);
    for (int k = 0; k < 10; ++k) {
        for (int i = 0; i < 3; ++i) single.advance(u);
        triple.advance(u);
        ASSERT_LT((single.state() - triple.state()).norm(), 1e-12 * (1.0 + single.state().norm()));
    }
    EXPECT_EQ(samplesPerStep(sys, 0.3), 3);
    EXPECT_THROW(triple.prepare(0.25), std::invalid_argument);
    EXPECT_THROW(triple.prepare(0.05), std::invalid_argument);
}

TEST(HeldInputStepper, SharedModelAndMapStepAsItsOwn) {
    const auto sys = std::make_shared<const StateSpace>(tf({2, 1}, {1, 0.4, 9}));
    HeldInputStepper own(*sys), shared(sys);
    own.prepare(0.05);
    EXPECT_FALSE(shared.isPreparedFor(0.05));
    shared.prepare(std::make_shared<const HeldInputMap>(heldInputMap(*sys, 0.05)));
    EXPECT_TRUE(shared.isPreparedFor(0.05 * (1 + 1e-14)));
    EXPECT_FALSE(shared.isPreparedFor(0.06));
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.7);
    for (int k = 0; k < 20; ++k) {
        own.advance(u);
        shared.advance(u);
    }
    EXPECT_EQ(own.state(), shared.state());
    const auto other = std::make_shared<const HeldInputMap>(heldInputMap(tf({1}, {1, 1}), 0.05));
    EXPECT_THROW(shared.prepare(other), std::invalid_argument);
    EXPECT_THROW(heldInputMap(*sys, -0.05), std::invalid_argument);
}

TEST(HeldInputStepper, RejectsAStateOfTheWrongSize) {
    HeldInputStepper stepper(tf({1}, {1, 1}));
    EXPECT_THROW(stepper.setState(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::lti
