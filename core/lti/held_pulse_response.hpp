// The sampled impulse response of a continuous system as a sampled unit sees it: a unit input
// held over the first sample, the output read at the end of each sample.
#pragma once

#include "core/lti/state_space.hpp"

#include <cstddef>
#include <vector>

namespace avcosim::lti {

// Samples 0 .. taps-1 of the response of a continuous single-input single-output system to an
// input of 1 held over [0, h) and 0 after, each read at the end of the sample it follows:
// r[0] = 0, r[1] = C Bd + D, r[k] = C Ad^(k-1) Bd, with Ad, Bd the exact zero-order-hold map over
// h. Throws std::invalid_argument unless the system is continuous SISO and h > 0.
std::vector<double> heldPulseResponse(const StateSpace& continuous, double h, std::size_t taps);

}  // namespace avcosim::lti
