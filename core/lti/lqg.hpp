// Linear-quadratic-Gaussian design: state feedback, Kalman filter and their combination.
#pragma once

#include "core/lti/state_space.hpp"

#include <string>
#include <vector>

namespace avcosim::lti {

// K minimising the integral of x'Qx + u'Ru + 2x'Nu for x' = Ax + Bu: u = -K x, K = R^-1 (B'X + N').
Eigen::MatrixXd lqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R, const Eigen::MatrixXd& N = Eigen::MatrixXd());

// Steady-state Kalman gain L for x' = Ax + w, y = Cx + v with E[ww'] = W, E[vv'] = V, E[wv'] = S
// (the dual Riccati equation): x^' = A x^ + L (y - C x^).
Eigen::MatrixXd kalmanGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::MatrixXd& W,
                           const Eigen::MatrixXd& V, const Eigen::MatrixXd& S = Eigen::MatrixXd());

// Weights of the LQG design; an empty matrix means the identity of the right size.
struct LqgWeights {
    Eigen::MatrixXd state;        // Q, n x n
    Eigen::MatrixXd control;      // R, controls x controls
    Eigen::MatrixXd disturbance;  // intensity of the white noise entering at the disturbance inputs
    Eigen::MatrixXd noise;        // intensity of the white noise added to the measurements
};

// Continuous LQG controller of a continuous plant, with inputs named as the measurements and
// outputs as the controls: x^' = A x^ + Bu u + L (y - Cy x^ - Dyu u), u = -K x^. The noise at
// the disturbance inputs reaches the measurements through Dyd too; the filter accounts for it.
// Throws std::invalid_argument for unknown names or badly sized weights, std::runtime_error when
// a Riccati equation has no stabilising solution or the closed loop is not stable.
StateSpace lqgController(const StateSpace& plant, const std::vector<std::string>& measurements,
                         const std::vector<std::string>& controls, const std::vector<std::string>& disturbances,
                         const LqgWeights& weights = {});

}  // namespace avcosim::lti
