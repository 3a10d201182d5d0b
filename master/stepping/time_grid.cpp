#include "stepping/time_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::master {

namespace {
// A remainder below this fraction of a step is rounding in (stop - start) / h, not a real
// partial step: 100 s at h = 0.01 must give 10000 steps, not 10000 plus a 1e-13 s sliver.
constexpr double kGridRoundingFraction = 1e-9;
}

TimeGrid::TimeGrid(double startTime, double stopTime, double stepSize)
    : start_(startTime), stop_(stopTime), step_(stepSize) {
    if (!std::isfinite(startTime) || !std::isfinite(stopTime) || !std::isfinite(stepSize))
        throw std::invalid_argument("time grid: start, stop and step must be finite numbers");
    if (!(stepSize > 0.0))
        throw std::invalid_argument("time grid: step size must be positive, got " + std::to_string(stepSize));
    if (!(stopTime > startTime))
        throw std::invalid_argument("time grid: stop time " + std::to_string(stopTime) +
                                    " must be after start time " + std::to_string(startTime));
    const double ratio = (stopTime - startTime) / stepSize;
    const double whole = std::floor(ratio);
    steps_ = static_cast<std::int64_t>(whole);
    if (ratio - whole > kGridRoundingFraction * std::max(1.0, ratio) || steps_ == 0) ++steps_;
}

double TimeGrid::time(std::int64_t n) const {
    if (n >= steps_) return stop_;
    return start_ + static_cast<double>(n) * step_;
}

}  // namespace avcosim::master
