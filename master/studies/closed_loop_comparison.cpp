#include "studies/closed_loop_comparison.hpp"

#include "recorder/csv_recorder.hpp"

#include "signal/metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::master {

namespace {

std::vector<double> inWindow(const std::vector<double>& time, const std::vector<double>& values, double from,
                             double to) {
    std::vector<double> selected;
    for (std::size_t i = 0; i < time.size(); ++i)
        if (time[i] >= from && time[i] <= to) selected.push_back(values[i]);
    if (selected.empty())
        throw std::runtime_error("no sample in the window [" + std::to_string(from) + ", " + std::to_string(to) + "]");
    return selected;
}

}  // namespace

double windowedRms(const CsvTable& table, const std::string& column, double from, double to) {
    return signal::rms(inWindow(table.column("time"), table.column(column), from, to));
}

ClosedLoopComparison compareWithMonolithic(const ClosedLoopDesign& design, const std::filesystem::path& cosimCsv,
                                           double h, double from, double to,
                                           const std::filesystem::path& monolithicCsv) {
    const CsvTable table = CsvTable::read(cosimCsv);
    const auto& time = table.column("time");
    for (std::size_t n = 1; n < time.size(); ++n)
        if (std::abs(time[n] - time[n - 1] - h) > 1e-9 * h * static_cast<double>(n))
            throw std::runtime_error(cosimCsv.string() + ": rows are not on a uniform grid of step " +
                                     std::to_string(h) + " (row " + std::to_string(n + 1) + ")");
    const auto& d = table.column(kDisturbanceColumn);
    const auto& cosim = table.column(kX2Column);
    const std::vector<double> mono = monolithicX2(design, true, d, h);
    {
        CsvRecorder out(monolithicCsv, {"d", "x2"});
        for (std::size_t n = 0; n < time.size(); ++n) out.writeRow(time[n], std::array{d[n], mono[n]});
    }
    std::vector<double> difference(cosim.size());
    for (std::size_t n = 0; n < cosim.size(); ++n) difference[n] = cosim[n] - mono[n];

    ClosedLoopComparison c;
    c.cosimRms = signal::rms(inWindow(time, cosim, from, to));
    c.monolithicRms = signal::rms(inWindow(time, mono, from, to));
    c.rmsGapPercent = 100.0 * std::abs(c.cosimRms - c.monolithicRms) / c.monolithicRms;
    c.trajectoryErrorPercent = 100.0 * signal::rms(inWindow(time, difference, from, to)) / c.monolithicRms;
    return c;
}

}  // namespace avcosim::master
