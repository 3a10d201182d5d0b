// Parts of a recorded series the studies score: a steady-state window of a series sampled at a
// fixed rate (sample k at k / rate), and the rows of a run whose time lies in a window.
#pragma once

#include <span>
#include <vector>

namespace avcosim::master {

struct Window {
    double from = 0.0, to = 0.0;  // s
};

// Samples of x (sample k at time k / sampleRate) whose time lies in [from, to). Throws
// std::invalid_argument when the window holds none.
std::span<const double> inWindow(std::span<const double> x, const Window& w, double sampleRate);

// values[i] for the rows with from <= time[i] <= to, in order. Throws std::runtime_error when no
// row is in the window.
std::vector<double> valuesInTimeWindow(std::span<const double> time, std::span<const double> values, double from,
                                       double to);

// RMS of valuesInTimeWindow(time, values, from, to).
double windowedRms(std::span<const double> time, std::span<const double> values, double from, double to);

}  // namespace avcosim::master
