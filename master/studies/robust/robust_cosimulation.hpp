// One co-simulated run of the robust study's loop (robust_loop_system.hpp) at h = 0.01 s by
// Jacobi, scored from memory: RMS of x2 and of the actuator force fs over [10, 100] s, and
// whether the run diverged.
#pragma once

#include "master/studies/robust/robust_loop_system.hpp"

#include <filesystem>
#include <string>

namespace avcosim::master {

inline constexpr double kRobustStopTime = 100.0;
inline constexpr double kRobustStep = 0.01;
// RMS from 10 s on: the colouring filter (time constant 4 s) starts at rest.
inline constexpr double kRobustWindowStart = 10.0;

struct LoopRms {
    double x2 = 0.0, fs = 0.0;
    // Why the run diverged, empty when it did not: it stopped early (a unit's output overflowed;
    // the RMS figures are then NaN and the CSV holds the rows up to there), or x2 grows by a
    // factor of 10 within the window.
    std::string divergence;
};

// Writes folder/<csv stem>.ssd and folder/<csv> (the products) and runs the loop. A run that
// fails is a divergence, not an error.
LoopRms cosimulate(const RobustLoopRun& run, const std::filesystem::path& folder, const std::string& csv);

}  // namespace avcosim::master
