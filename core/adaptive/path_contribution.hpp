// What a path driven by the control signal adds to a sensor, predicted from an FIR estimate h
// of that path and the controls already sent: c(n) = sum_{k>=1} h[k] u(n-k).
//
// A sampled loop cannot see u(n) in the measurement of the same instant (the control is computed
// from that measurement), so h[0] is left out: for a strictly proper plant sampled with a hold
// it is zero anyway, and in an identified estimate it is noise.
#pragma once

#include "core/adaptive/tapped_delay_line.hpp"

#include <span>
#include <vector>

namespace avcosim::adaptive {

class PathContribution {
public:
    // Throws std::invalid_argument naming `what` for no taps or a non-finite tap.
    PathContribution(std::vector<double> pathTaps, const char* what);

    // Contribution of the past controls to the current measurement.
    double predicted() const;
    // Call once per sample with the control just sent.
    void record(double control) { controls_.push(control); }
    std::span<const double> taps() const { return taps_; }
    TappedDelayLine& controlHistory() { return controls_; }
    const TappedDelayLine& controlHistory() const { return controls_; }
    void reset() { controls_.clear(); }

private:
    std::vector<double> taps_;
    TappedDelayLine controls_;  // window()[k] = u(n-1-k)
};

}  // namespace avcosim::adaptive
