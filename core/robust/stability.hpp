// Stability of a continuous-time state-space system, judged from the eigenvalues of A.
#pragma once

#include "lti/state_space.hpp"

namespace avcosim::robust {

// Largest real part of the eigenvalues of A (-infinity for a system without states).
double spectralAbscissa(const Eigen::MatrixXd& A);

// True when every eigenvalue has real part below -margin (margin >= 0 guards against poles
// that are on the imaginary axis up to rounding).
bool isStable(const lti::StateSpace& sys, double margin = 0.0);

// Throws std::invalid_argument naming `what` when sys is discrete-time, which the robust
// tools do not handle.
void requireContinuous(const lti::StateSpace& sys, const std::string& what);

}  // namespace avcosim::robust
