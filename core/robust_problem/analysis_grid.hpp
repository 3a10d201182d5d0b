// The frequency grid of the study's mu analyses and syntheses.
#pragma once

#include "core/lti/state_space.hpp"

#include <vector>

namespace avcosim::robust_problem {

// 10^-2 .. 10^3 rad/s with `points` logarithmically spaced frequencies, plus the natural and damped
// frequencies of the lightly damped poles of `loop` (damping ratio < 0.3 within the range): with
// dampers of 0.01 N.s/m the carts' resonances are far narrower than any logarithmic spacing.
std::vector<double> analysisGrid(const lti::StateSpace& loop, int points = 100);

}  // namespace avcosim::robust_problem
