#include "master/campaign/run_stability.hpp"

#include "core/signal/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace avcosim::campaign {

namespace {

bool allFinite(std::span<const double> x) {
    return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

StabilityVerdict judgeStability(std::span<const double> am2, std::span<const double> u, std::span<const double> fs,
                                const master::Window& window, double sampleRate) {
    StabilityVerdict v;
    for (const auto& [name, series] : {std::pair{"am2", am2}, std::pair{"u", u}, std::pair{"fs", fs}}) {
        if (!allFinite(series)) {
            v.growth = std::numeric_limits<double>::infinity();
            v.reason = std::string("a value of ") + name + " is not finite";
            return v;
        }
    }
    const double middle = 0.5 * (window.from + window.to);
    const auto first = master::inWindow(am2, {window.from, middle}, sampleRate);
    const auto second = master::inWindow(am2, {middle, window.to}, sampleRate);
    if (first.size() < 1 || second.size() < 1) throw std::invalid_argument("the scored window holds too few samples");
    const double early = signal::rms(first), late = signal::rms(second);
    v.growth = early > 0.0 ? late / early : (late > 0.0 ? std::numeric_limits<double>::infinity() : 1.0);
    v.stable = v.growth <= kGrowthLimit;
    if (!v.stable) {
        char text[160];
        std::snprintf(text, sizeof text, "the residual am2 grows: RMS %.4g over %.3g-%.3g s, %.4g over %.3g-%.3g s",
                      early, window.from, middle, late, middle, window.to);
        v.reason = text;
    }
    return v;
}

}  // namespace avcosim::campaign
