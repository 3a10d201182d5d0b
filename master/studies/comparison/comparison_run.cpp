#include "studies/comparison/comparison_run.hpp"

#include "adaptive/unit_support.hpp"
#include "recorder/csv_table.hpp"
#include "stepping/run_requests.hpp"
#include "studies/adaptive/study_systems.hpp"
#include "system/ssd_writer.hpp"

#include <chrono>
#include <stdexcept>

namespace avcosim::master::comparison {

RunRecord runComparison(const std::filesystem::path& folder, const std::string& tag,
                        const DisturbanceCase& disturbance, const ComparedController* controller, double stopTime,
                        std::int64_t noiseSeed) {
    SystemDescription system;
    system.name = tag;
    // Plant first in element order: Gauss-Seidel breaks the plant <-> controller cycle there.
    system.components = {adaptive_study::adaptivePlant(noiseSeed), disturbance.source};
    system.connections = {{"disturbance", "d", "plant", "d"}};
    std::vector<std::string> recorded{"plant.am1", "plant.am2", "plant.fs", "disturbance.d"};
    if (controller) {
        system.components.push_back(controller->unit);
        for (const auto& [plantOutput, controllerInput] : controller->measurements)
            system.connections.push_back({"plant", plantOutput, "controller", controllerInput});
        system.connections.push_back({"controller", controller->output, "plant", "u"});
        recorded.push_back("controller." + controller->output);
    }
    system.defaultExperiment = {0.0, stopTime};
    const auto ssd = folder / (tag + ".ssd");
    writeSystemDescription(system, ssd);

    RunRecord r;
    r.csv = tag + ".csv";
    const auto start = std::chrono::steady_clock::now();
    const RunSummary summary = runSystemFile(
        ssd, {{std::nullopt, stopTime, 1.0 / adaptive::studySampleRate}, Algorithm::GaussSeidel, recorded, folder / r.csv});
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<std::string> expectedOrder =
        controller ? std::vector<std::string>{"disturbance", "plant", "controller"}
                   : std::vector<std::string>{"disturbance", "plant"};
    if (summary.steppingOrder != expectedOrder)
        throw std::runtime_error(tag + ": expected the stepping order disturbance, plant" +
                                 (controller ? ", controller" : ""));

    const CsvTable table = CsvTable::read(folder / r.csv);
    r.time = table.column("time");
    r.am1 = table.column("plant.am1");
    r.am2 = table.column("plant.am2");
    r.fs = table.column("plant.fs");
    r.d = table.column("disturbance.d");
    r.u = controller ? table.column("controller." + controller->output) : std::vector<double>(r.time.size(), 0.0);
    r.secondsPerSample = elapsed / double(table.rows());
    return r;
}

}  // namespace avcosim::master::comparison
