// Spectral abscissa (the stability measure used by the robust tools) and the continuous-time
// requirement they share; lti::isStable is the yes/no test.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust {

// Largest real part of the eigenvalues of A (-infinity for a system without states).
double spectralAbscissa(const Eigen::MatrixXd& A);

// Throws std::invalid_argument naming `what` when sys is discrete-time, which the robust
// tools do not handle.
void requireContinuous(const lti::StateSpace& sys, const std::string& what);

}  // namespace avcosim::robust
