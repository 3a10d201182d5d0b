#include "master/studies/closed_loop/closed_loop_comparison.hpp"

#include "master/recorder/csv_recorder.hpp"
#include "master/studies/common/series_window.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace avcosim::master {

ClosedLoopComparison compareWithMonolithic(const ClosedLoopDesign& design, const TimeSeriesRecorder& run, double h,
                                           double from, double to, const std::filesystem::path& monolithicCsv) {
    const auto& time = run.time();
    for (std::size_t n = 1; n < time.size(); ++n)
        if (std::abs(time[n] - time[n - 1] - h) > 1e-9 * h * static_cast<double>(n))
            throw std::runtime_error("the run's points are not on a uniform grid of step " + std::to_string(h) +
                                     " (point " + std::to_string(n) + ")");
    const auto& d = run.column(kDisturbanceColumn);
    const auto& cosim = run.column(kX2Column);
    const std::vector<double> mono = monolithicX2(design, true, d, h);
    {
        CsvRecorder out(monolithicCsv, {"d", "x2"});
        for (std::size_t n = 0; n < time.size(); ++n) out.writeRow(time[n], std::array{d[n], mono[n]});
    }
    std::vector<double> difference(cosim.size());
    for (std::size_t n = 0; n < cosim.size(); ++n) difference[n] = cosim[n] - mono[n];

    ClosedLoopComparison c;
    c.cosimRms = windowedRms(time, cosim, from, to);
    c.monolithicRms = windowedRms(time, mono, from, to);
    c.rmsGapPercent = 100.0 * std::abs(c.cosimRms - c.monolithicRms) / c.monolithicRms;
    c.trajectoryErrorPercent = 100.0 * windowedRms(time, difference, from, to) / c.monolithicRms;
    return c;
}

}  // namespace avcosim::master
