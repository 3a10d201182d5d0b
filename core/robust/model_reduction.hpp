// Order reduction by balanced truncation (SLICOT AB09AD for stable systems, AB09MD otherwise:
// the stable part is reduced and the unstable part kept as it is).
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust {

struct ReducedModel {
    lti::StateSpace system;  // same D, inputs, outputs and sample time as the original
    // Hankel singular values of the stable part of the original, decreasing.
    Eigen::VectorXd hankelSingularValues;
    int unstableStates = 0;  // kept unreduced
    // 2 * sum of the discarded Hankel singular values: ||G - Gr||_inf <= errorBound.
    double errorBound = 0.0;
};

// order: the wanted number of states, 0 <= order <= states; the result may have fewer when the
// stable part has a lower minimal order (the discarded values are then at rounding level).
// Throws std::invalid_argument when order is out of range or below the number of unstable
// states, or for a system with poles on the imaginary axis; SlicotError when SLICOT fails.
ReducedModel balancedTruncation(const lti::StateSpace& sys, int order);

// The reduced system alone.
lti::StateSpace reduceOrder(const lti::StateSpace& sys, int order);

}  // namespace avcosim::robust
