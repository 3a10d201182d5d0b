// The ways to run: a system from an .ssd file (`avcosim run`), a system held in memory (the
// studies) and a single FMU (`avcosim simulate`). All go through CoSimulation and write a CSV;
// a system in memory may have further observers (an in-memory recorder) see the run too.
#pragma once

#include "master/stepping/co_simulation.hpp"
#include "master/stepping/experiment.hpp"
#include "master/stepping/observer.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace avcosim::master {

struct RunRequest {
    ExperimentSettings experiment;
    Algorithm algorithm = Algorithm::Jacobi;
    std::vector<std::string> recorded;  // empty: every output
    std::filesystem::path output;
    std::optional<double> tolerance{};  // handed to every unit by fmi2SetupExperiment when given
};

struct RunSummary {
    std::filesystem::path output;
    // Beside the CSV, "<name>.notes.txt": grid, algorithm, stepping order, how each input is
    // coupled, and the notes (ordering cycles, algebraic loops and where they are delayed).
    std::filesystem::path notesFile;
    std::int64_t rows = 0;  // communication points written, start included
    std::vector<std::string> columns;
    std::vector<std::string> steppingOrder;
    std::vector<std::string> notes;
};

// Columns "<component>.<variable>"; the .ssd's DefaultExperiment supplies missing start/stop.
RunSummary runSystemFile(const std::filesystem::path& ssdFile, const RunRequest& request);

// As runSystemFile for a system already in memory (its folder resolves relative sources); the
// observers see the run beside the CSV, which is written first at every point.
RunSummary runSystem(const SystemDescription& system, const RunRequest& request,
                     std::span<Observer* const> observers);

// One FMU as a system of one component named after the file; plain variable names as columns;
// the unit's DefaultExperiment supplies missing start, stop and step; startValues are set
// before initialization (an unknown name is an error naming the unit and the name).
RunSummary simulateUnit(const std::filesystem::path& fmuFile, const std::vector<SsdParameter>& startValues,
                        const RunRequest& request);

}  // namespace avcosim::master
