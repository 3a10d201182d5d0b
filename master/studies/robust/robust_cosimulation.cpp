#include "master/studies/robust/robust_cosimulation.hpp"

#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/series_window.hpp"
#include "master/system/ssd_writer.hpp"

#include <cstdio>
#include <limits>
#include <stdexcept>

namespace avcosim::master {

namespace {

// A run counts as diverged when x2's RMS over the second half of the window is this many times
// that over the first half.
constexpr double kGrowthFactor = 10.0;

std::string fixed(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

}  // namespace

LoopRms cosimulate(const RobustLoopRun& run, const std::filesystem::path& folder, const std::string& csv) {
    SystemDescription system = robustLoopSystem(run);
    system.folder = folder;
    writeSystemDescription(system, folder / (csv.substr(0, csv.size() - 4) + ".ssd"));
    RecordedRun recorded;
    try {
        recorded = runRecorded(system, {{std::nullopt, kRobustStopTime, kRobustStep}, Algorithm::Jacobi, {}, folder / csv});
    } catch (const std::runtime_error& e) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, e.what()};
    }
    const auto& time = recorded.series.time();
    const auto& x2 = recorded.series.column(kRobustX2);
    LoopRms rms{windowedRms(time, x2, kRobustWindowStart, kRobustStopTime),
                windowedRms(time, recorded.series.column(kRobustForce), kRobustWindowStart, kRobustStopTime), {}};
    // A loop driven by stationary noise has about the same RMS in both halves of the window; an
    // unstable one that has not overflowed yet grows by orders of magnitude.
    const double middle = 0.5 * (kRobustWindowStart + kRobustStopTime);
    const double early = windowedRms(time, x2, kRobustWindowStart, middle);
    const double late = windowedRms(time, x2, middle, kRobustStopTime);
    if (!(late <= kGrowthFactor * early))
        rms.divergence = "x2 grows: RMS " + fixed(late) + " m over [" + fixed(middle) + ", " + fixed(kRobustStopTime) +
                         "] s against " + fixed(early) + " m over [" + fixed(kRobustWindowStart) + ", " + fixed(middle) +
                         "] s";
    return rms;
}

}  // namespace avcosim::master
