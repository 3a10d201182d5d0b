// Scores a closed-loop co-simulation CSV against the monolithic solution driven by the same
// recorded disturbance.
#pragma once

#include "recorder/csv_table.hpp"
#include "studies/closed_loop_setup.hpp"

#include <filesystem>
#include <string>

namespace avcosim::master {

// RMS of a column over the rows with from <= time <= to; throws if no row is in the window.
double windowedRms(const CsvTable& table, const std::string& column, double from, double to);

struct ClosedLoopComparison {
    double cosimRms = 0.0, monolithicRms = 0.0;  // of x2 over the window
    double rmsGapPercent = 0.0;                   // |cosim - monolithic| / monolithic RMS
    double trajectoryErrorPercent = 0.0;          // RMS of the x2 difference / monolithic RMS
};

// Reads x2 and d from cosimCsv (a run at uniform step h), computes the monolithic x2 from that
// d, writes it (time, d, x2) to monolithicCsv and compares over [from, to].
ClosedLoopComparison compareWithMonolithic(const ClosedLoopDesign& design, const std::filesystem::path& cosimCsv,
                                           double h, double from, double to,
                                           const std::filesystem::path& monolithicCsv);

}  // namespace avcosim::master
