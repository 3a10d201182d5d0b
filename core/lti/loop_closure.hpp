// The one operation behind every interconnection (connect, series, parallel, feedback, lft):
// static feedback around an open system.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::lti {

// Stacks the systems side by side (block-diagonal A, B, C, D; names concatenated). Static
// blocks take the sample time of the dynamic ones; dynamic blocks must share one sample time.
StateSpace append(const std::vector<StateSpace>& blocks);

// For the open system x' = A x + B v, y = C x + D v, imposes v = F y + G w and returns the
// system from w to z = H y + J w (names left empty). The loop y = C x + D (F y + G w) must be
// well-posed: I - D F invertible; otherwise std::invalid_argument names the output signals on
// the algebraic loop (or their indices when unnamed).
StateSpace closeLoop(const StateSpace& open, const Eigen::MatrixXd& F, const Eigen::MatrixXd& G,
                     const Eigen::MatrixXd& H, const Eigen::MatrixXd& J);

}  // namespace avcosim::lti
