// Fixed FIR filter y(n) = sum_k h[k] x(n-k), with its own delay line.
#pragma once

#include "core/adaptive/tapped_delay_line.hpp"

#include <span>
#include <vector>

namespace avcosim::adaptive {

class FirFilter {
public:
    // Throws std::invalid_argument naming `what` for no taps or a non-finite tap.
    explicit FirFilter(std::vector<double> taps, const char* what = "FIR filter");

    // Pushes x and returns the filter output at this sample.
    double filter(double x);
    std::span<const double> taps() const { return taps_; }
    const TappedDelayLine& delayLine() const { return line_; }
    TappedDelayLine& delayLine() { return line_; }
    void reset() { line_.clear(); }

private:
    std::vector<double> taps_;
    TappedDelayLine line_;
};

// Throws std::invalid_argument naming `what` if taps is empty or holds a non-finite value.
void requireFiniteTaps(std::span<const double> taps, const char* what);
// The same check, handing the taps back, for member initialisers.
std::vector<double> checkedTaps(std::vector<double> taps, const char* what);

}  // namespace avcosim::adaptive
