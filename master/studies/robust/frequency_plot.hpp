// Curves from a CSV whose first column is the abscissa (a frequency, on a log axis by default),
// drawn by a gnuplot script kept beside the PNG so that the plot can be redrawn from the files.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::master {

struct FrequencyPlot {
    std::filesystem::path csv;  // absolute
    std::filesystem::path png;  // absolute; the script is the same name with .gp
    std::string title, xLabel, yLabel;
    std::vector<std::pair<std::string, std::string>> series;  // column name, legend
    bool logX = true;
    bool logY = false;
};

// Returns the reason when the plot could not be drawn (unknown column, gnuplot missing or failing).
std::optional<std::string> drawFrequencyPlot(const FrequencyPlot& plot);

}  // namespace avcosim::master
