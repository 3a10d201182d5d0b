#include "core/lti/lqg.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/riccati.hpp"
#include "core/lti/stability.hpp"

#include <stdexcept>

namespace avcosim::lti {
namespace {

using Eigen::MatrixXd;

MatrixXd weightOrIdentity(const MatrixXd& weight, Eigen::Index size, const char* name) {
    if (weight.size() == 0) return MatrixXd::Identity(size, size);
    if (weight.rows() != size || weight.cols() != size)
        throw std::invalid_argument(std::string("lqgController: weight '") + name + "' is " +
                                    std::to_string(weight.rows()) + "x" + std::to_string(weight.cols()) +
                                    ", expected " + std::to_string(size) + "x" + std::to_string(size));
    return weight;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace

MatrixXd lqrGain(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
    const MatrixXd X = solveCare(A, B, Q, R, N);
    const MatrixXd XBN = N.size() == 0 ? MatrixXd(X * B) : MatrixXd(X * B + N);
    return R.llt().solve(XBN.transpose());
}

MatrixXd kalmanGain(const MatrixXd& A, const MatrixXd& C, const MatrixXd& W, const MatrixXd& V, const MatrixXd& S) {
    // The filter equation is the control equation of the dual system (A', C').
    return lqrGain(A.transpose(), C.transpose(), W, V, S).transpose();
}

StateSpace lqgController(const StateSpace& plant, const std::vector<std::string>& measurements,
                         const std::vector<std::string>& controls, const std::vector<std::string>& disturbances,
                         const LqgWeights& weights) {
    plant.validate();
    if (plant.isDiscrete()) throw std::invalid_argument("lqgController: the plant must be continuous");
    if (measurements.empty() || controls.empty())
        throw std::invalid_argument("lqgController: needs at least one measurement and one control");
    // Plant seen by the design: inputs [disturbances; controls], outputs the measurements.
    const StateSpace P = selectSignals(plant, measurements, joined(disturbances, controls));
    const auto n = P.states();
    const auto nd = static_cast<Eigen::Index>(disturbances.size());
    const auto nu = static_cast<Eigen::Index>(controls.size());
    const auto ny = static_cast<Eigen::Index>(measurements.size());
    const MatrixXd Bd = P.B.leftCols(nd), Bu = P.B.rightCols(nu);
    const MatrixXd Dyd = P.D.leftCols(nd), Dyu = P.D.rightCols(nu);

    const MatrixXd Q = weightOrIdentity(weights.state, n, "state");
    const MatrixXd R = weightOrIdentity(weights.control, nu, "control");
    const MatrixXd Wd = weightOrIdentity(weights.disturbance, nd, "disturbance");
    const MatrixXd V = weightOrIdentity(weights.noise, ny, "noise");

    const MatrixXd K = lqrGain(P.A, Bu, Q, R);
    const MatrixXd L = kalmanGain(P.A, P.C, Bd * Wd * Bd.transpose(), Dyd * Wd * Dyd.transpose() + V,
                                  Bd * Wd * Dyd.transpose());
    StateSpace controller;
    controller.A = P.A - Bu * K - L * P.C + L * Dyu * K;
    controller.B = L;
    controller.C = -K;
    controller.D = MatrixXd::Zero(nu, ny);
    controller.inputs = measurements;
    controller.outputs = controls;

    const StateSpace closed = lowerLft(P, controller, static_cast<int>(ny), static_cast<int>(nu));
    if (!isStable(closed))
        throw std::runtime_error("lqgController: the closed loop is not stable (largest pole real part " +
                                 std::to_string(poles(closed).real().maxCoeff()) + ")");
    return controller;
}

}  // namespace avcosim::lti
