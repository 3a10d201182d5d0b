// Normalised misalignment of an estimated impulse response against the true one, in dB:
// 10 log10(||h_hat - h||^2 / ||h||^2), the shorter response padded with zeros.
#pragma once

#include <span>

namespace avcosim::adaptive {

// Throws std::invalid_argument if the true response is all zero.
double misalignmentDb(std::span<const double> estimate, std::span<const double> truth);

}  // namespace avcosim::adaptive
