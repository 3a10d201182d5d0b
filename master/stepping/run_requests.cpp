#include "master/stepping/run_requests.hpp"

#include "master/recorder/csv_file_observer.hpp"
#include "master/system/ssd_reader.hpp"

#include <fstream>
#include <stdexcept>

namespace avcosim::master {

namespace {

// How the values in the CSV were coupled, so that the file can be read without the command.
void writeRunNotes(const RunSummary& summary, const TimeGrid& grid, Algorithm algorithm,
                   std::optional<double> tolerance) {
    if (summary.notesFile.has_parent_path()) std::filesystem::create_directories(summary.notesFile.parent_path());
    std::ofstream out(summary.notesFile);
    out.precision(15);
    out << "csv: " << summary.output.filename().string() << "\n"
        << "grid: t = " << grid.startTime() << " + n * " << grid.nominalStep() << " s up to " << grid.stopTime()
        << " s (" << grid.steps() << " steps, the last one shortened when needed to land on the stop time)\n"
        << "algorithm: " << algorithmName(algorithm) << "\n";
    if (tolerance) out << "tolerance: " << *tolerance << " (fmi2SetupExperiment)\n";
    out << "stepping order:";
    for (const auto& name : summary.steppingOrder) out << ' ' << name;
    out << "\n";
    if (algorithm == Algorithm::Jacobi)
        out << "coupling: every unit's inputs at point n are the outputs of point n, so an output at point n+1 "
               "reflects inputs of point n (one step of delay on every connection)\n";
    else
        out << "coupling: units step in the order above; an input from a unit stepped earlier in the same round "
               "takes that unit's output at point n+1, an input from one stepped later (a delayed connection) its "
               "output at point n\n";
    for (const auto& note : summary.notes) out << "note: " << note << "\n";
    if (!out) throw std::runtime_error("cannot write " + summary.notesFile.string());
}

RunSummary execute(CoSimulation& simulation, const TimeGrid& grid, const RunRequest& request,
                   std::span<Observer* const> observers) {
    RunSummary summary{request.output, std::filesystem::path(request.output).replace_extension(".notes.txt"),
                       grid.steps() + 1, simulation.columnNames(), simulation.steppingOrder(), simulation.notes()};
    // Written before the run, so that a run that fails still says how it was coupled.
    writeRunNotes(summary, grid, request.algorithm, request.tolerance);
    CsvFileObserver csv(request.output);
    std::vector<Observer*> all{&csv};
    all.insert(all.end(), observers.begin(), observers.end());
    simulation.run(grid, all);
    return summary;
}

RunSummary runDescribedSystem(const SystemDescription& system, const RunRequest& request,
                              const std::string& defaultsSource, std::span<Observer* const> observers) {
    const ExperimentSettings defaults{system.defaultExperiment.startTime, system.defaultExperiment.stopTime,
                                      std::nullopt};
    const TimeGrid grid = resolveGrid(request.experiment, defaults, defaultsSource);
    CoSimulation simulation(system, {request.algorithm, request.recorded, true, request.tolerance});
    return execute(simulation, grid, request, observers);
}

}  // namespace

RunSummary runSystemFile(const std::filesystem::path& ssdFile, const RunRequest& request) {
    return runDescribedSystem(readSystemDescription(ssdFile), request, ssdFile.string(), {});
}

RunSummary runSystem(const SystemDescription& system, const RunRequest& request,
                     std::span<Observer* const> observers) {
    return runDescribedSystem(system, request, "system '" + system.name + "'", observers);
}

RunSummary simulateUnit(const std::filesystem::path& fmuFile, const std::vector<SsdParameter>& startValues,
                        const RunRequest& request) {
    SystemDescription system;
    system.name = fmuFile.stem().string();
    system.folder = std::filesystem::current_path();
    system.components.push_back({system.name, std::filesystem::absolute(fmuFile).string(), {}, startValues});
    CoSimulation simulation(system, {request.algorithm, request.recorded, false, request.tolerance});
    const importer::ModelDescription& unit = simulation.description(0);
    const ExperimentSettings defaults{unit.startTime, unit.stopTime, unit.stepSize};
    const TimeGrid grid = resolveGrid(request.experiment, defaults, fmuFile.string());
    return execute(simulation, grid, request, {});
}

}  // namespace avcosim::master
