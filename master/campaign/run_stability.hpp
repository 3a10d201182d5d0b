// Whether a co-simulated run is stable, judged from the run itself: every recorded value finite,
// and the residual not growing over the scored window, i.e. the RMS of am2 over the window's
// second half at most kGrowthLimit times that over its first half. Under the campaign's
// stationary disturbances a stable loop keeps that ratio near 1 (an adaptive filter still
// converging lowers it); a loop with a pole outside the unit circle grows geometrically. A factor
// of 2 (6 dB) is far above the few percent by which the RMS of a stationary residual varies
// between windows of a second or more, and detects any growth faster than ln 2 per half-window
// (0.17 /s over a 12 s run); a slower divergence passes as stable over so short a run.
#pragma once

#include "master/studies/common/series_window.hpp"

#include <span>
#include <string>

namespace avcosim::campaign {

inline constexpr double kGrowthLimit = 2.0;

struct StabilityVerdict {
    bool stable = false;
    double growth = 0.0;  // RMS second half / RMS first half (infinite when not finite)
    std::string reason;   // why not stable; empty when stable
};

// am2, u, fs: one value per communication point (sample k at k / sampleRate). Throws
// std::invalid_argument when the window holds fewer than two samples.
StabilityVerdict judgeStability(std::span<const double> am2, std::span<const double> u, std::span<const double> fs,
                                const master::Window& window, double sampleRate);

}  // namespace avcosim::campaign
