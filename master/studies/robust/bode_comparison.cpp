#include "master/studies/robust/bode_comparison.hpp"

#include "master/studies/common/gnuplot_plot.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/robust_problem/disturbance_loop.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace avcosim::master {

namespace {

constexpr int kPoints = 400;
const std::vector<std::string> kOutputs{"xm2", "am2", "am3", "fs"};

}  // namespace

std::vector<std::string> writeBodeComparison(const plant::Structure& structure,
                                             const std::vector<robust_problem::StudyController>& controllers,
                                             const std::filesystem::path& folder) {
    std::vector<std::pair<std::string, lti::StateSpace>> loops{{"open", robust_problem::disturbanceLoop(structure, std::nullopt)}};
    for (const auto& c : controllers)
        loops.emplace_back(c.key, robust_problem::disturbanceLoop(structure, c.controller, c.model));

    const auto csv = folder / "bode.csv";
    std::ofstream out(csv);
    if (!out) throw std::runtime_error("cannot write " + csv.string());
    out.precision(8);
    out << "frequency";
    for (const auto& [key, loop] : loops)
        for (const auto& o : kOutputs) out << ',' << key << '_' << o;
    out << '\n';
    for (const double w : lti::logspace(-1.0, 2.0, kPoints)) {
        out << w;
        for (const auto& [key, loop] : loops) {
            const Eigen::MatrixXcd G = lti::freqResponse(loop, w);
            for (Eigen::Index i = 0; i < G.rows(); ++i) out << ',' << 20.0 * std::log10(std::abs(G(i, 0)));
        }
        out << '\n';
    }
    out.close();

    std::vector<std::string> plots;
    for (const auto& o : kOutputs) {
        TimePlot plot{.png = folder / ("bode_" + o + ".png"),
                      .title = "dist -> " + o + ": open vs closed loop (each on its design model)",
                      .yLabel = "magnitude [dB]",
                      .series = {},
                      .xLabel = "frequency [rad/s]",
                      .logX = true};
        for (const auto& [key, loop] : loops) plot.series.push_back({csv, key + "_" + o, key});
        const auto failure = drawTimePlot(plot);
        plots.push_back(failure ? plot.png.filename().string() + ": not drawn: " + *failure : plot.png.filename().string());
    }
    return plots;
}

}  // namespace avcosim::master
