// What a study hands over: named figures, each traced to the CSV and time window it came
// from (metrics.json), the same as a Markdown table with the study's text (report.md), and
// plots (PNG via gnuplot; a plot that cannot be drawn is said so in the report). Figures that
// do not fit one number (a design's record, per-controller results) go into metrics.json as
// sections beside the figures. Each file is written once, by write().
#pragma once

#include "master/studies/common/gnuplot_plot.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master {

struct Figure {
    std::string name;         // key in metrics.json, e.g. "rms_x2_closed_jacobi"
    double value = 0.0;
    std::string unit;         // "m", "%", "dB", ...
    std::string description;  // one line for the table
    std::vector<std::string> sources;  // CSV file names (relative to the study folder)
    double from = 0.0, to = 0.0;       // time window of the data
};

class StudyReport {
public:
    StudyReport(std::filesystem::path folder, std::string title);

    void addParagraph(std::string markdown) { paragraphs_.push_back(std::move(markdown)); }
    void addFigure(Figure figure) { figures_.push_back(std::move(figure)); }
    // metrics.json key -> value, after "study" and "figures" in the order first added; a key
    // given again replaces its value. Throws std::invalid_argument for "study" and "figures".
    void setSection(const std::string& key, nlohmann::ordered_json value);
    // Draws now; PNG names are relative to the study folder.
    void addPlot(TimePlot plot);
    const std::vector<Figure>& figures() const { return figures_; }
    // Writes metrics.json and report.md. Throws std::runtime_error when a file cannot be written.
    void write() const;

private:
    std::filesystem::path folder_;
    std::string title_;
    std::vector<std::string> paragraphs_, plots_, plotFailures_;
    std::vector<Figure> figures_;
    nlohmann::ordered_json sections_ = nlohmann::ordered_json::object();
};

}  // namespace avcosim::master
