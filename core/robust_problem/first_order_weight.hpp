// First-order uncertainty weight from three magnitudes, as MATLAB's makeweight(dc, [w, 1], hf).
#pragma once

#include "core/lti/state_space.hpp"

#include <string>

namespace avcosim::robust_problem {

// W(s) = (hf s + dc c) / (s + c): |W(0)| = dc, |W(j inf)| = hf, and |W(j crossover)| = 1 when
//   hf^2 w^2 + dc^2 c^2 = w^2 + c^2,  i.e.  c = crossover sqrt((hf^2 - 1) / (1 - dc^2)).
// Requires 0 <= dc < 1 < hf (a weight rising through 1) or hf < 1 < dc (falling through 1), and
// crossover > 0; throws std::invalid_argument otherwise.
lti::StateSpace firstOrderWeight(double dc, double crossover, double hf, std::string input = {},
                                 std::string output = {});

// The pole c of that weight (rad/s).
double firstOrderWeightPole(double dc, double crossover, double hf);

}  // namespace avcosim::robust_problem
