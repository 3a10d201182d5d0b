#include "master/studies/comparison/comparison_run.hpp"

#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/system/ssd_writer.hpp"

#include <stdexcept>

namespace avcosim::master::comparison {

RunRecord runComparison(const std::filesystem::path& folder, const std::string& tag,
                        const DisturbanceCase& disturbance, const ComparedController* controller, double stopTime,
                        std::int64_t noiseSeed) {
    return runComparison(folder, tag, disturbance, controller, stopTime, adaptivePlant(noiseSeed));
}

RunRecord runComparison(const std::filesystem::path& folder, const std::string& tag,
                        const DisturbanceCase& disturbance, const ComparedController* controller, double stopTime,
                        const SsdComponent& plant) {
    SystemDescription system;
    system.name = tag;
    system.folder = folder;
    // Plant first in element order: Gauss-Seidel breaks the plant <-> controller cycle there.
    system.components = {plant, disturbance.source};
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
    const RecordedRun run = runRecorded(
        system, {{std::nullopt, stopTime, 1.0 / adaptive::studySampleRate}, Algorithm::GaussSeidel, recorded, folder / r.csv});
    const std::vector<std::string> expectedOrder =
        controller ? std::vector<std::string>{"disturbance", "plant", "controller"}
                   : std::vector<std::string>{"disturbance", "plant"};
    if (run.summary.steppingOrder != expectedOrder)
        throw std::runtime_error(tag + ": expected the stepping order disturbance, plant" +
                                 (controller ? ", controller" : ""));

    const TimeSeriesRecorder& series = run.series;
    r.time = series.time();
    r.am1 = series.column("plant.am1");
    r.am2 = series.column("plant.am2");
    r.fs = series.column("plant.fs");
    r.d = series.column("disturbance.d");
    r.u = controller ? series.column("controller." + controller->output) : std::vector<double>(r.time.size(), 0.0);
    r.secondsPerSample = run.seconds / double(series.rows());
    return r;
}

}  // namespace avcosim::master::comparison
