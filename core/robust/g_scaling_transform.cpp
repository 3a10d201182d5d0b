#include "core/robust/g_scaling_transform.hpp"

#include "core/lti/riccati.hpp"
#include "core/robust/stability.hpp"

#include <stdexcept>

namespace avcosim::robust {

GScalingTransform gScalingTransform(const lti::StateSpace& h) {
    using Eigen::MatrixXd;
    const Eigen::Index n = h.states();
    if (h.inputCount() != 1 || h.outputCount() != 1 || h.D(0, 0) != 0.0)
        throw std::invalid_argument("gScalingTransform: h must be SISO and strictly proper");
    if (n > 0 && !(spectralAbscissa(h.A) < 0.0)) throw std::invalid_argument("gScalingTransform: h must be stable");
    // Pi as [Phi; I]~ [[0, S], [S', J]] [Phi; I], Phi = (sI - A)^-1 B: the state x is driven by the
    // second input (h x gives h u2), y by the first (h y gives h u1).
    MatrixXd A = MatrixXd::Zero(2 * n, 2 * n), B = MatrixXd::Zero(2 * n, 2), S = MatrixXd::Zero(2 * n, 2);
    A.topLeftCorner(n, n) = h.A;
    A.bottomRightCorner(n, n) = h.A;
    B.block(0, 1, n, 1) = h.B;
    B.block(n, 0, n, 1) = h.B;
    S.block(0, 0, n, 1) = -h.C.transpose();
    S.block(n, 1, n, 1) = h.C.transpose();
    const MatrixXd J = Eigen::Vector2d(1.0, -1.0).asDiagonal();
    const MatrixXd X = lti::solveIndefiniteCare(A, B, MatrixXd::Zero(2 * n, 2 * n), J, S);
    const MatrixXd F = J * (B.transpose() * X + S.transpose());  // J^-1 = J

    GScalingTransform t;
    t.psi.A = A;
    t.psi.B = B;
    t.psi.C = F;
    t.psi.D = MatrixXd::Identity(2, 2);
    // d = F2 xi + w = v gives w = v - F2 xi; c = F1 xi + z.
    t.twoPort.A = A - B.col(1) * F.row(1);
    t.twoPort.B.resize(2 * n, 2);
    t.twoPort.B << B.col(1), B.col(0);
    t.twoPort.C.resize(2, 2 * n);
    t.twoPort.C << F.row(0), -F.row(1);
    t.twoPort.D.resize(2, 2);
    t.twoPort.D << 0.0, 1.0, 1.0, 0.0;
    if (n > 0 && !(spectralAbscissa(t.twoPort.A) < 0.0))
        throw std::runtime_error("gScalingTransform: the two-port of the factor is not stable");
    return t;
}

}  // namespace avcosim::robust
