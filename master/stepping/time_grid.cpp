#include "master/stepping/time_grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace avcosim::master {

namespace {
// A remainder below this fraction of a step is rounding in (stop - start) / h, not a real
// partial step: 100 s at h = 0.01 must give 10000 steps, not 10000 plus a 1e-13 s sliver.
constexpr double kGridRoundingFraction = 1e-9;
// Point n is t0 + n*h with n converted to double: exact for every n up to 2^53, so that is the
// longest grid whose points can all be told apart by their index.
constexpr double kMaxSteps = 9007199254740992.0;  // 2^53

// The shortest decimal form that reads back to the same double ("1e-12", not "0.000000").
std::string text(double value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}
}  // namespace

TimeGrid::TimeGrid(double startTime, double stopTime, double stepSize)
    : start_(startTime), stop_(stopTime), step_(stepSize) {
    if (!std::isfinite(startTime) || !std::isfinite(stopTime) || !std::isfinite(stepSize))
        throw std::invalid_argument("time grid: start, stop and step must be finite numbers, got start " +
                                    text(startTime) + " s, stop " + text(stopTime) + " s, step " + text(stepSize) +
                                    " s");
    if (!(stepSize > 0.0))
        throw std::invalid_argument("time grid: step size must be positive, got " + text(stepSize) + " s");
    if (!(stopTime > startTime))
        throw std::invalid_argument("time grid: stop time " + text(stopTime) + " s must be after start time " +
                                    text(startTime) + " s");
    const double span = stopTime - startTime;
    if (!std::isfinite(span))
        throw std::invalid_argument("time grid: the run from " + text(startTime) + " s to " + text(stopTime) +
                                    " s is longer than a double can hold");
    const double ratio = span / stepSize;
    if (!(ratio <= kMaxSteps))
        throw std::invalid_argument("time grid: " + text(span) + " s in steps of " + text(stepSize) + " s make " +
                                    text(ratio) + " steps, more than 2^53 = 9007199254740992, the most a grid "
                                    "counts exactly");
    // Each point is rounded to the spacing of doubles near the largest time involved; a step longer
    // than twice that spacing keeps every point strictly after the one before it.
    const double largest = std::max({std::abs(startTime), std::abs(stopTime), span});
    const double spacing = std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest;
    if (!(stepSize > 2.0 * spacing))
        throw std::invalid_argument("time grid: step " + text(stepSize) + " s is below the resolution of time near " +
                                    text(largest) + " s (doubles " + text(spacing) +
                                    " s apart): communication points would coincide");
    const double whole = std::floor(ratio);
    steps_ = static_cast<std::int64_t>(whole);
    if (ratio - whole > kGridRoundingFraction * std::max(1.0, ratio) || steps_ == 0) ++steps_;
    const double last = stop_ - time(steps_ - 1);
    lastStep_ = std::abs(last - step_) <= kGridRoundingFraction * step_ ? step_ : last;
}

double TimeGrid::time(std::int64_t n) const {
    if (n >= steps_) return stop_;
    return start_ + static_cast<double>(n) * step_;
}

}  // namespace avcosim::master
