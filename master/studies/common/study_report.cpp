#include "master/studies/common/study_report.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace avcosim::master {

namespace {

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::ofstream openForWriting(const std::filesystem::path& file) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    return out;
}

}  // namespace

StudyReport::StudyReport(std::filesystem::path folder, std::string title)
    : folder_(std::move(folder)), title_(std::move(title)) {}

void StudyReport::addPlot(TimePlot plot) {
    const std::string name = plot.png.string();
    plot.png = folder_ / plot.png;
    for (auto& s : plot.series) s.csv = folder_ / s.csv;
    if (const auto failure = drawTimePlot(plot))
        plotFailures_.push_back(name + ": not drawn: " + *failure);
    else
        plots_.push_back(name);
}

void StudyReport::setSection(const std::string& key, nlohmann::ordered_json value) {
    if (key == "study" || key == "figures")
        throw std::invalid_argument("metrics.json section '" + key + "' would replace the report's own");
    sections_[key] = std::move(value);
}

void StudyReport::write() const {
    nlohmann::ordered_json metrics;
    metrics["study"] = title_;
    for (const auto& f : figures_)
        metrics["figures"][f.name] = {{"value", f.value},       {"unit", f.unit},
                                      {"description", f.description}, {"sources", f.sources},
                                      {"window", {f.from, f.to}}};
    for (const auto& [key, value] : sections_.items()) metrics[key] = value;
    openForWriting(folder_ / "metrics.json") << metrics.dump(2) << '\n';

    auto md = openForWriting(folder_ / "report.md");
    md << "# " << title_ << "\n\n";
    for (const auto& p : paragraphs_) md << p << "\n\n";
    // A study that writes its figures in its own tables (and metrics.json) gets no empty table here.
    if (!figures_.empty()) {
        md << "| figure | value | unit | what | from (CSV, time window) |\n|---|---:|---|---|---|\n";
        for (const auto& f : figures_) {
            std::string sources;
            for (const auto& s : f.sources) sources += (sources.empty() ? "" : ", ") + s;
            // A figure of a design (no recorded run behind it) has no CSV and no time window.
            const std::string origin = sources.empty() ? std::string("–")
                                                       : sources + ", " + shortNumber(f.from) + "–" + shortNumber(f.to) + " s";
            md << "| `" << f.name << "` | " << shortNumber(f.value) << " | " << f.unit << " | " << f.description
               << " | " << origin << " |\n";
        }
        md << "\n";
    }
    for (const auto& p : plots_) md << "![" << p << "](" << p << ")\n\n";
    for (const auto& failure : plotFailures_) md << "Plot " << failure << "\n\n";
}

}  // namespace avcosim::master
