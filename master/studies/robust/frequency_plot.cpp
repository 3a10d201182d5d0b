#include "frequency_plot.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace avcosim::master {

namespace {

std::vector<std::string> headerOf(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line, field;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream fields(line);
    while (std::getline(fields, field, ',')) names.push_back(field);
    return names;
}

// gnuplot string literal in single quotes ('' escapes a quote).
std::string literal(const std::string& text) {
    std::string q = "'";
    for (char ch : text) q += ch == '\'' ? std::string("''") : std::string(1, ch);
    return q + "'";
}

}  // namespace

std::optional<std::string> drawFrequencyPlot(const FrequencyPlot& plot) {
    const auto header = headerOf(plot.csv);
    std::ostringstream script;
    script << "set terminal pngcairo size 1000,550 noenhanced\nset output " << literal(plot.png.string()) << "\n"
           << "set datafile separator ','\n" << (plot.logX ? "set logscale x\n" : "") << (plot.logY ? "set logscale y\n" : "")
           << "set grid\nset key outside right\nset title " << literal(plot.title) << "\nset xlabel "
           << literal(plot.xLabel) << "\nset ylabel " << literal(plot.yLabel) << "\nplot ";
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const auto column = std::find(header.begin(), header.end(), plot.series[i].first);
        if (column == header.end()) return "no column '" + plot.series[i].first + "' in " + plot.csv.string();
        script << (i ? ", " : "") << literal(plot.csv.string()) << " using 1:" << (column - header.begin() + 1)
               << " every ::1 with lines title " << literal(plot.series[i].second);
    }
    script << "\n";
    auto scriptFile = plot.png;
    scriptFile.replace_extension(".gp");
    std::ofstream(scriptFile) << script.str();
    const int status = std::system(("gnuplot " + literal(scriptFile.string()) + " 2>/dev/null").c_str());
    if (status == -1 || !WIFEXITED(status)) return "cannot run gnuplot";
    if (WEXITSTATUS(status) == 127) return "gnuplot is not installed";
    if (WEXITSTATUS(status) != 0) return "gnuplot failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
    return std::nullopt;
}

}  // namespace avcosim::master
