// Diagonal similarity scaling of a state-space system (SLICOT TB01ID on [A B; C 0]), so that the
// rows and columns of its system matrix have comparable norms. The input-output map is unchanged;
// Riccati-based syntheses on plants built from many series blocks (D-scaled plants, with
// coefficients from 1e-6 to 1e8) need it to succeed where a controller provably exists.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust {

// Throws SlicotError when TB01ID fails and std::invalid_argument for non-finite entries.
lti::StateSpace balancedStates(const lti::StateSpace& sys);

}  // namespace avcosim::robust
