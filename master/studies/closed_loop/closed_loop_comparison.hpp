// Scores a closed-loop co-simulation, as recorded in memory, against the monolithic solution
// driven by the same recorded disturbance.
#pragma once

#include "master/recorder/time_series_recorder.hpp"
#include "master/studies/closed_loop/closed_loop_setup.hpp"

#include <filesystem>

namespace avcosim::master {

struct ClosedLoopComparison {
    double cosimRms = 0.0, monolithicRms = 0.0;  // of x2 over the window
    double rmsGapPercent = 0.0;                   // |cosim - monolithic| / monolithic RMS
    double trajectoryErrorPercent = 0.0;          // RMS of the x2 difference / monolithic RMS
};

// Takes x2 and d from the record of a run at uniform step h, computes the monolithic x2 from that
// d, writes it (time, d, x2) to monolithicCsv and compares over [from, to]. Throws
// std::runtime_error when the rows are not on the grid of step h or the window holds none.
ClosedLoopComparison compareWithMonolithic(const ClosedLoopDesign& design, const TimeSeriesRecorder& cosim, double h,
                                           double from, double to, const std::filesystem::path& monolithicCsv);

}  // namespace avcosim::master
