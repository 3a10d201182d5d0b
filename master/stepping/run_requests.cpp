#include "stepping/run_requests.hpp"

#include "system/ssd_reader.hpp"

namespace avcosim::master {

namespace {

RunSummary execute(CoSimulation& simulation, const TimeGrid& grid, const RunRequest& request) {
    CsvRecorder recorder(request.output, simulation.columnNames());
    simulation.run(grid, recorder);
    return {request.output, grid.steps() + 1, simulation.columnNames(), simulation.steppingOrder(),
            simulation.notes()};
}

}  // namespace

RunSummary runSystemFile(const std::filesystem::path& ssdFile, const RunRequest& request) {
    const SystemDescription system = readSystemDescription(ssdFile);
    const ExperimentSettings defaults{system.defaultExperiment.startTime, system.defaultExperiment.stopTime,
                                      std::nullopt};
    const TimeGrid grid = resolveGrid(request.experiment, defaults, ssdFile.string());
    CoSimulation simulation(system, {request.algorithm, request.recorded, true});
    return execute(simulation, grid, request);
}

RunSummary simulateUnit(const std::filesystem::path& fmuFile, const std::vector<SsdParameter>& startValues,
                        const RunRequest& request) {
    SystemDescription system;
    system.name = fmuFile.stem().string();
    system.folder = std::filesystem::current_path();
    system.components.push_back({system.name, std::filesystem::absolute(fmuFile).string(), {}, startValues});
    CoSimulation simulation(system, {request.algorithm, request.recorded, false});
    const importer::ModelDescription& unit = simulation.description(0);
    const ExperimentSettings defaults{unit.startTime, unit.stopTime, unit.stepSize};
    const TimeGrid grid = resolveGrid(request.experiment, defaults, fmuFile.string());
    return execute(simulation, grid, request);
}

}  // namespace avcosim::master
