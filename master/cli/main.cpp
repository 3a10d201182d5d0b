// avcosim: runs FMI 2.0 co-simulation units, SSP systems of them, and the named studies.
// Every failure ends with one line "avcosim: error: ..." on stderr and exit code 1; what was
// recorded before the failure stays in the CSV.
#include "stepping/run_requests.hpp"
#include "studies/study_registry.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace {

using namespace avcosim::master;

// "NAME=VALUE" -> a start value typed by the variable itself.
SsdParameter parseStartValue(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--start expects NAME=VALUE, got '" + text + "'");
    return {text.substr(0, eq), std::nullopt, text.substr(eq + 1)};
}

void printSummary(const RunSummary& summary) {
    for (const auto& note : summary.notes) std::cerr << "avcosim: note: " << note << '\n';
    std::cout << "wrote " << summary.rows << " rows of " << summary.columns.size() << " variables to "
              << summary.output.string() << '\n';
}

struct GridOptions {
    std::optional<double> stop, step, start;
    void add(CLI::App& command) {
        command.add_option("--stop-time", stop, "stop time in s (default: DefaultExperiment)");
        command.add_option("--step", step, "communication step in s");
        command.add_option("--start-time", start, "start time in s (default: DefaultExperiment or 0)");
    }
    ExperimentSettings settings() const { return {start, stop, step}; }
};

int run(int argc, char** argv) {
    CLI::App app{"avcosim: FMI 2.0 co-simulation master of the active vibration control study"};
    app.require_subcommand(1);

    CLI::App* simulate = app.add_subcommand("simulate", "run one FMI 2.0 co-simulation FMU");
    std::string fmu;
    std::vector<std::string> starts, recordedUnit;
    std::string unitOutput;
    GridOptions unitGrid;
    simulate->add_option("fmu", fmu, "the .fmu file")->required();
    unitGrid.add(*simulate);
    simulate->add_option("--start", starts, "NAME=VALUE start value (repeatable)");
    simulate->add_option("--record", recordedUnit, "variable to record (repeatable; default: every output)");
    simulate->add_option("--output", unitOutput, "CSV file (default: <unit>.csv)");

    CLI::App* runSystem = app.add_subcommand("run", "run an SSP system (.ssd) of FMUs");
    std::string ssd, algorithm = "jacobi", systemOutput;
    std::vector<std::string> recordedSystem;
    GridOptions systemGrid;
    runSystem->add_option("ssd", ssd, "the .ssd file")->required();
    systemGrid.add(*runSystem);
    runSystem->add_option("--algorithm", algorithm, "jacobi or gauss-seidel");
    runSystem->add_option("--record", recordedSystem, "<component>.<variable> to record (default: every output)");
    runSystem->add_option("--output", systemOutput, "CSV file (default: <system>.csv)");

    CLI::App* study = app.add_subcommand("study", "run a named comparison into DIR/NAME/");
    std::string studyName, studyOutput = "results";
    bool list = false;
    study->add_option("name", studyName, "study name (see --list)");
    study->add_option("--output", studyOutput, "results folder");
    study->add_flag("--list", list, "print the names of the studies");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    if (*simulate) {
        std::vector<SsdParameter> startValues;
        for (const auto& s : starts) startValues.push_back(parseStartValue(s));
        const std::filesystem::path path(fmu);
        const RunRequest request{unitGrid.settings(), Algorithm::Jacobi, recordedUnit,
                                 unitOutput.empty() ? path.stem().string() + ".csv" : unitOutput};
        printSummary(simulateUnit(path, startValues, request));
    } else if (*runSystem) {
        const std::filesystem::path path(ssd);
        const RunRequest request{systemGrid.settings(), parseAlgorithm(algorithm), recordedSystem,
                                 systemOutput.empty() ? path.stem().string() + ".csv" : systemOutput};
        printSummary(runSystemFile(path, request));
    } else if (list) {
        for (const auto& entry : studies()) std::cout << entry.name << '\n';
    } else {
        if (studyName.empty()) throw std::invalid_argument("give a study name or --list");
        const auto folder = runStudy(studyName, studyOutput);
        std::cout << "study " << studyName << " written to " << folder.string() << '\n';
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        // One line, whatever the unit's log messages inside the error contain.
        std::string message = e.what();
        for (char& ch : message)
            if (ch == '\n') ch = ' ';
        std::cerr << "avcosim: error: " << message << '\n';
        return 1;
    }
}
