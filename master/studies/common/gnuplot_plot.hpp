// Curves of CSV columns against the first column (time, or a frequency, an order...) as PNG,
// drawn by a gnuplot script kept beside the PNG so that every plot can be redrawn from the files.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace avcosim::master {

struct PlotSeries {
    std::filesystem::path csv;  // first column is the abscissa (CsvRecorder writes time there)
    std::string column;
    std::string title;
};

struct TimePlot {
    std::filesystem::path png;
    std::string title, yLabel;
    std::vector<PlotSeries> series;
    double from = 0.0, to = 0.0;  // abscissa window; from >= to: the whole range of the data
    std::string xLabel = "time [s]";
    bool logX = false, logY = false;
    bool points = false;  // a dot per row (a scatter) instead of lines through them; NaN rows are skipped
};

// Draws the plot; returns the reason when it could not (gnuplot missing or failing, unknown
// column), so that a study can say so in its report and still write everything else.
std::optional<std::string> drawTimePlot(const TimePlot& plot);

// Draws the plots with one run of gnuplot (each still with its own script beside its PNG); returns
// the reason when it could not draw them all, as drawTimePlot.
std::optional<std::string> drawTimePlots(std::span<const TimePlot> plots);

}  // namespace avcosim::master
