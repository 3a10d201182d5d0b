#include "master/studies/common/gnuplot_plot.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <variant>

namespace avcosim::master {

namespace {

// 1-based column of name in the CSV header (gnuplot's numbering), or 0.
int columnNumber(const std::filesystem::path& csv, const std::string& name) {
    std::ifstream in(csv);
    std::string header, field;
    std::getline(in, header);
    std::stringstream fields(header);
    for (int i = 1; std::getline(fields, field, ','); ++i)
        if (field == name) return i;
    return 0;
}

std::string quoted(const std::string& text) {
    std::string q = "\"";
    for (char ch : text) q += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
    return q + "\"";
}

// Writes the plot's script beside its PNG; returns its path, or the reason it could not.
std::variant<std::filesystem::path, std::string> writeScript(const TimePlot& plot) {
    std::ostringstream script;
    // Each script starts from gnuplot's defaults, also when it runs after another one.
    // The key goes below the axes: beside them, long legends squeeze the plot to a sliver.
    script << "reset\n"
           << "set terminal pngcairo size 1000,560 noenhanced\n"
           << "set output " << quoted(plot.png.string()) << "\n"
           << "set datafile separator ','\n"
           << "set title " << quoted(plot.title) << "\n"
           << "set xlabel " << quoted(plot.xLabel) << "\nset ylabel " << quoted(plot.yLabel) << "\n"
           << (plot.logX ? "set logscale x\n" : "") << (plot.logY ? "set logscale y\n" : "")
           << "set grid\nset key below\n";
    if (plot.from < plot.to) script << "set xrange [" << plot.from << ":" << plot.to << "]\n";
    script << "plot ";
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const auto& s = plot.series[i];
        const int column = columnNumber(s.csv, s.column);
        if (column == 0) return "no column '" + s.column + "' in " + s.csv.string();
        script << (i ? ", " : "") << quoted(s.csv.string()) << " using 1:" << column << " every ::1 with "
               << (plot.points ? "points pt 7 ps 0.6" : "lines") << " title " << quoted(s.title);
    }
    script << "\n";

    auto scriptFile = plot.png;
    scriptFile.replace_extension(".gp");
    if (!(std::ofstream(scriptFile) << script.str())) return "cannot write " + scriptFile.string();
    return scriptFile;
}

}  // namespace

std::optional<std::string> drawTimePlot(const TimePlot& plot) { return drawTimePlots({&plot, 1}); }

std::optional<std::string> drawTimePlots(std::span<const TimePlot> plots) {
    std::string command = "gnuplot";
    for (const TimePlot& plot : plots) {
        auto script = writeScript(plot);
        if (const auto* failure = std::get_if<std::string>(&script)) return *failure;
        command += " " + quoted(std::get<std::filesystem::path>(script).string());
    }
    const int status = std::system((command + " 2>/dev/null").c_str());
    if (status == -1 || !WIFEXITED(status)) return "cannot run gnuplot";
    if (WEXITSTATUS(status) == 127) return "gnuplot is not installed";
    if (WEXITSTATUS(status) != 0) return "gnuplot failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
    return std::nullopt;
}

}  // namespace avcosim::master
