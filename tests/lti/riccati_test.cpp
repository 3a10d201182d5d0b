#include "core/lti/lqg.hpp"
#include "core/lti/riccati.hpp"

#include <gtest/gtest.h>

namespace avcosim::lti {
namespace {

using Eigen::MatrixXd;

MatrixXd scalar(double v) { return MatrixXd::Constant(1, 1, v); }

bool hurwitz(const MatrixXd& A) { return Eigen::EigenSolver<MatrixXd>(A).eigenvalues().real().maxCoeff() < 0.0; }

TEST(Care, ScalarMatchesTheClosedForm) {
    // 2 a x - x^2 b^2 / r + q = 0  =>  x = r (a + sqrt(a^2 + q b^2 / r)) / b^2.
    for (const double a : {-2.0, 0.0, 1.0, 5.0}) {
        const double b = 0.5, q = 3.0, r = 2.0;
        const MatrixXd X = solveCare(scalar(a), scalar(b), scalar(q), scalar(r));
        EXPECT_NEAR(X(0, 0), r * (a + std::sqrt(a * a + q * b * b / r)) / (b * b), 1e-12 * (1 + std::abs(a)));
    }
}

TEST(Care, DoubleIntegratorMatchesTheClosedForm) {
    MatrixXd A(2, 2), B(2, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    const MatrixXd X = solveCare(A, B, MatrixXd::Identity(2, 2), scalar(1.0));
    MatrixXd expected(2, 2);
    expected << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
    EXPECT_LT((X - expected).norm(), 1e-12);
}

// Two carts between walls, springs k, dampers b, force on cart 2: 4 states, lightly damped.
struct TwoCarts {
    MatrixXd A = MatrixXd::Zero(4, 4), B = MatrixXd::Zero(4, 1);
    TwoCarts() {
        const double k = 2.0, b = 0.01;
        A.topRightCorner(2, 2).setIdentity();
        A.bottomLeftCorner(2, 2) << -2 * k, k, k, -2 * k;
        A.bottomRightCorner(2, 2) << -2 * b, b, b, -2 * b;
        B(3, 0) = 1.0;
    }
};

TEST(Care, FourStateProblemHasASmallResidualAndStabilises) {
    const TwoCarts plant;
    MatrixXd Q = MatrixXd::Identity(4, 4);
    Q(0, 0) = 10.0;
    const MatrixXd R = scalar(0.1);
    MatrixXd N = MatrixXd::Zero(4, 1);
    N(1, 0) = 0.2;  // a cross term, to exercise its removal
    for (const MatrixXd& cross : {MatrixXd(), N}) {
        const MatrixXd X = solveCare(plant.A, plant.B, Q, R, cross);
        EXPECT_LT(careResidual(plant.A, plant.B, Q, R, cross, X), 1e-9);
        EXPECT_LT((X - X.transpose()).norm(), 1e-14 * X.norm());
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(X).eigenvalues().minCoeff(), 0.0);
        const MatrixXd K = lqrGain(plant.A, plant.B, Q, R, cross);
        EXPECT_TRUE(hurwitz(plant.A - plant.B * K));
    }
}

TEST(Care, KalmanGainIsTheDualOfTheControlGain) {
    // Scalar x' = a x + w, y = x + v: p = a v + sqrt(a^2 v^2 + w v), L = p / v.
    const double a = 1.5, w = 2.0, v = 0.5;
    const MatrixXd L = kalmanGain(scalar(a), scalar(1.0), scalar(w), scalar(v));
    EXPECT_NEAR(L(0, 0), (a * v + std::sqrt(a * a * v * v + w * v)) / v, 1e-12);
}

TEST(Care, IndefiniteWeightHasItsStabilisingSolution) {
    // Scalar a = -2, b = 1, q = 1, r = -1: x^2 - 4x + 1 = 0, stabilising root 2 - sqrt(3)
    // (a - b r^-1 b x = -2 + x < 0); the other root 2 + sqrt(3) is not.
    const MatrixXd X = solveIndefiniteCare(scalar(-2.0), scalar(1.0), scalar(1.0), scalar(-1.0));
    EXPECT_NEAR(X(0, 0), 2.0 - std::sqrt(3.0), 1e-12);
    // a = -1, q = 1, r = -1: x^2 - 2x + 1 = 0, a double root whose closed loop is at 0: none.
    EXPECT_THROW(solveIndefiniteCare(scalar(-1.0), scalar(1.0), scalar(1.0), scalar(-1.0)), std::runtime_error);
    EXPECT_THROW(solveIndefiniteCare(scalar(-1.0), scalar(1.0), scalar(1.0), scalar(0.0)), std::invalid_argument);
}

TEST(Care, RefusesUnsolvableAndMalformedProblems) {
    // Unstable mode that the input cannot reach: no stabilising solution.
    EXPECT_THROW(solveCare(scalar(1.0), scalar(0.0), scalar(1.0), scalar(1.0)), std::runtime_error);
    EXPECT_THROW(solveCare(scalar(1.0), scalar(1.0), scalar(1.0), scalar(-1.0)), std::invalid_argument);
    EXPECT_THROW(solveCare(scalar(1.0), MatrixXd::Ones(2, 1), scalar(1.0), scalar(1.0)), std::invalid_argument);
    EXPECT_THROW(solveCare(scalar(std::nan("")), scalar(1.0), scalar(1.0), scalar(1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::lti
