// Time-series plots of CSV columns as PNG, drawn by piping a script to gnuplot.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::master {

struct PlotSeries {
    std::filesystem::path csv;  // written by CsvRecorder: first column is time
    std::string column;
    std::string title;
};

struct TimePlot {
    std::filesystem::path png;
    std::string title, yLabel;
    std::vector<PlotSeries> series;
    double from = 0.0, to = 0.0;  // time window
};

// Draws the plot; returns the reason when it could not (gnuplot missing or failing, unknown
// column), so that a study can say so in its report and still write everything else.
std::optional<std::string> drawTimePlot(const TimePlot& plot);

}  // namespace avcosim::master
