// SISO rational transfer functions as state space.
#pragma once

#include "core/lti/state_space.hpp"

#include <string>
#include <vector>

namespace avcosim::lti {

// num(s)/den(s), coefficients in descending powers (MATLAB's tf([1 50], [1 500])), realised in
// controllable canonical form with n = degree of den. Leading zeros are ignored. Throws
// std::invalid_argument for an empty or zero denominator, non-finite coefficients, or an
// improper function (deg num > deg den). sampleTime > 0 makes it a function of z instead.
StateSpace tf(std::vector<double> num, std::vector<double> den, std::string input = {}, std::string output = {},
              double sampleTime = 0.0);

}  // namespace avcosim::lti
