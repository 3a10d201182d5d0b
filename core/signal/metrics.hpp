// Scalar figures of a recorded signal.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::signal {

// All throw std::invalid_argument for an empty sequence.
double mean(std::span<const double> x);
// Population variance (divides by N), so that rms^2 = variance + mean^2 holds exactly.
double variance(std::span<const double> x);
double rms(std::span<const double> x);
// rms over each full trailing window: element i is the rms of x[i .. i + window - 1]
// (x.size() - window + 1 values). Throws if window is 0 or longer than x.
std::vector<double> movingRms(std::span<const double> x, std::size_t window);
// 10 log10(reference / controlled) for two variances (or mean squares): positive when the
// controlled signal is smaller. Throws unless both are > 0 and finite.
double attenuationDb(double referenceVariance, double controlledVariance);

}  // namespace avcosim::signal
