#include "core/lti/interconnect.hpp"
#include "core/lti/lqg.hpp"
#include "core/lti/stability.hpp"

#include <gtest/gtest.h>

namespace avcosim::lti {
namespace {

using Eigen::MatrixXd;

// Mass-spring-damper m x'' + b x' + k x = d + u, measured position.
StateSpace massSpringDamper() {
    const double m = 1.0, k = 2.0, b = 0.01;
    StateSpace sys;
    sys.A.resize(2, 2);
    sys.A << 0, 1, -k / m, -b / m;
    sys.B.resize(2, 2);
    sys.B << 0, 0, 1 / m, 1 / m;
    sys.C.resize(1, 2);
    sys.C << 1, 0;
    sys.D = MatrixXd::Zero(1, 2);
    sys.inputs = {"d", "u"};
    sys.outputs = {"x"};
    return sys;
}

TEST(Lqg, MassSpringDamperClosedLoopIsStableAndBetterDamped) {
    const StateSpace plant = massSpringDamper();
    LqgWeights weights;
    weights.state = MatrixXd::Identity(2, 2) * 10.0;
    weights.noise = MatrixXd::Constant(1, 1, 1e-3);
    const StateSpace K = lqgController(plant, {"x"}, {"u"}, {"d"}, weights);
    EXPECT_EQ(K.states(), 2);
    EXPECT_EQ(K.inputs, (std::vector<std::string>{"x"}));
    EXPECT_EQ(K.outputs, (std::vector<std::string>{"u"}));
    EXPECT_FALSE(K.isDiscrete());

    // Closed independently of the design function, by names: u is the controller's output.
    const StateSpace closed = connect({plant, K}, {"d"}, {"x"});
    ASSERT_EQ(closed.states(), 4);
    EXPECT_TRUE(isStable(closed));
    // The open loop's poles sit 0.005 from the axis; the design must move them well left.
    EXPECT_LT(poles(closed).real().maxCoeff(), -0.1);
}

TEST(Lqg, ReportsBadNamesAndWeights) {
    const StateSpace plant = massSpringDamper();
    EXPECT_THROW(lqgController(plant, {"x"}, {"force"}, {"d"}), std::invalid_argument);
    LqgWeights weights;
    weights.control = MatrixXd::Identity(2, 2);
    EXPECT_THROW(lqgController(plant, {"x"}, {"u"}, {"d"}, weights), std::invalid_argument);
}

TEST(Lqg, UnstabilisablePlantIsRefused) {
    StateSpace plant = massSpringDamper();
    plant.A(1, 0) = 2.0;  // an unstable spring
    plant.B(1, 1) = 0.0;  // ... and a control that no longer acts
    EXPECT_THROW(lqgController(plant, {"x"}, {"u"}, {"d"}), std::runtime_error);
}

}  // namespace
}  // namespace avcosim::lti
