// Frequency response and its largest singular value.
#pragma once

#include "core/lti/state_space.hpp"

#include <vector>

namespace avcosim::lti {

// G(jw) = C (jwI - A)^-1 B + D for continuous systems, G(z) at z = e^(jwT) for discrete ones
// (omega in rad/s). Computed by an LU solve; throws std::invalid_argument when the point is a
// pole (the matrix is singular to working precision).
Eigen::MatrixXcd freqResponse(const StateSpace& sys, double omega);

struct PeakGain {
    double value = 0.0;  // largest singular value over the grid
    double omega = 0.0;  // where it occurs
};
// Largest singular value of the frequency response over the given frequencies (not empty).
PeakGain sigmaMax(const StateSpace& sys, const std::vector<double>& omegas);

// n frequencies spaced logarithmically from 10^lo to 10^hi inclusive (MATLAB's logspace).
std::vector<double> logspace(double lo, double hi, int n);

}  // namespace avcosim::lti
