#include "core/lti/state_space.hpp"

#include <gtest/gtest.h>

namespace avcosim::lti {
namespace {

// x' = a x + b u, y = x.
StateSpace firstOrder(double a, double b) {
    StateSpace sys;
    sys.A = Eigen::MatrixXd::Constant(1, 1, a);
    sys.B = Eigen::MatrixXd::Constant(1, 1, b);
    sys.C = Eigen::MatrixXd::Ones(1, 1);
    sys.D = Eigen::MatrixXd::Zero(1, 1);
    return sys;
}

TEST(DiscretizeZoh, DoubleIntegratorMatchesClosedForm) {
    StateSpace sys;
    sys.A.resize(2, 2);
    sys.A << 0, 1, 0, 0;
    sys.B.resize(2, 1);
    sys.B << 0, 1;
    sys.C = Eigen::MatrixXd::Identity(2, 2);
    sys.D = Eigen::MatrixXd::Zero(2, 1);
    for (const double h : {1e-3, 0.1, 2.5}) {
        const StateSpace d = discretizeZoh(sys, h);
        Eigen::MatrixXd Ad(2, 2), Bd(2, 1);
        Ad << 1, h, 0, 1;
        Bd << h * h / 2, h;
        EXPECT_LT((d.A - Ad).norm(), 1e-14 * (1 + h)) << "h = " << h;
        EXPECT_LT((d.B - Bd).norm(), 1e-14 * (1 + h * h)) << "h = " << h;
        EXPECT_EQ(d.C, sys.C);
        EXPECT_EQ(d.sampleTime, h);
    }
}

TEST(DiscretizeZoh, FirstOrderLagMatchesClosedForm) {
    const double a = -3.0, h = 0.2;
    const StateSpace d = discretizeZoh(firstOrder(a, 2.0), h);
    EXPECT_NEAR(d.A(0, 0), std::exp(a * h), 1e-15);
    EXPECT_NEAR(d.B(0, 0), 2.0 * (std::exp(a * h) - 1.0) / a, 1e-15);
}

TEST(DiscretizeZoh, RejectsDiscreteSystemsAndBadPeriods) {
    StateSpace sys = firstOrder(-1.0, 1.0);
    EXPECT_THROW(discretizeZoh(sys, 0.0), std::invalid_argument);
    EXPECT_THROW(discretizeZoh(sys, std::nan("")), std::invalid_argument);
    sys.sampleTime = 0.1;
    EXPECT_THROW(discretizeZoh(sys, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::lti
