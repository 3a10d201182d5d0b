// Poles and stability of a state-space system.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::lti {

// Eigenvalues of A.
Eigen::VectorXcd poles(const StateSpace& sys);

// Continuous: every pole has Re < -margin; discrete: every pole has |z| < 1 - margin.
bool isStable(const StateSpace& sys, double margin = 0.0);

}  // namespace avcosim::lti
