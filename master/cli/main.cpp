// avcosim: runs FMI 2.0 co-simulation units, SSP systems of them, the named studies and the campaign.
// Every failure ends with one line "avcosim: error: ..." on stderr and exit code 1; what was
// recorded before the failure stays in the CSV. A unit that crashes or (with --timeout) hangs
// ends the run the same way, see cli/unit_fault_report.hpp; after a crash the exit status is the
// signal's.
#include "master/campaign/campaign_command.hpp"
#include "master/cli/unit_fault_report.hpp"
#include "master/stepping/run_requests.hpp"
#include "master/studies/study_registry.hpp"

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
              << summary.output.string() << " (coupling notes in " << summary.notesFile.string() << ")\n";
}

// What `simulate` and `run` share: the file, the grid, what to record and where.
struct RunArguments {
    std::string file;
    std::optional<double> stop, step, start, tolerance, timeout;
    std::vector<std::string> recorded;
    std::string output;

    void add(CLI::App& command, const std::string& fileHelp, const std::string& recordHelp) {
        command.add_option("file", file, fileHelp)->required();
        command.add_option("--stop-time", stop, "stop time in s (default: DefaultExperiment)");
        command.add_option("--step", step, "communication step in s");
        command.add_option("--start-time", start, "start time in s (default: DefaultExperiment or 0)");
        command.add_option("--tolerance", tolerance, "relative tolerance handed to every unit (fmi2SetupExperiment)")
            ->check(CLI::PositiveNumber);
        command.add_option("--record", recorded, recordHelp);
        command.add_option("--output", output, "CSV file (default: <file name>.csv)");
        command.add_option("--timeout", timeout,
                           "seconds any one unit call may take; a call that takes longer ends the run, naming the "
                           "unit and the call and keeping the rows (default: no limit)")
            ->check(CLI::PositiveNumber);
    }
    // The --timeout watchdog, while the run lasts.
    std::unique_ptr<avcosim::importer::HangWatchdog> watchdog() const {
        return timeout ? avcosim::cli::startHangWatchdog(*timeout) : nullptr;
    }
    RunRequest request(Algorithm algorithm) const {
        const std::filesystem::path path(file);
        return {{start, stop, step}, algorithm, recorded, output.empty() ? path.stem().string() + ".csv" : output,
                tolerance};
    }
};

int run(int argc, char** argv) {
    CLI::App app{"avcosim: FMI 2.0 co-simulation master of the active vibration control study"};
    app.require_subcommand(1);

    CLI::App* simulate = app.add_subcommand("simulate", "run one FMI 2.0 co-simulation FMU");
    RunArguments unit;
    unit.add(*simulate, "the .fmu file", "variable to record (repeatable; default: every output)");
    std::vector<std::string> starts;
    simulate->add_option("--start", starts, "NAME=VALUE start value (repeatable)");

    CLI::App* runSystem = app.add_subcommand("run", "run an SSP system (.ssd) of FMUs");
    RunArguments system;
    system.add(*runSystem, "the .ssd file", "<component>.<variable> to record (default: every output)");
    std::string algorithm = "jacobi";
    runSystem->add_option("--algorithm", algorithm, "jacobi or gauss-seidel");

    CLI::App* study = app.add_subcommand("study", "run a named comparison into DIR/NAME/");
    std::string studyName, studyOutput = "results";
    bool list = false;
    study->add_option("name", studyName, "study name (see --list)");
    study->add_option("--output", studyOutput, "results folder");
    study->add_flag("--list", list, "print the names of the studies");

    avcosim::campaign::CampaignCommand campaign;
    campaign.add(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    if (campaign.chosen()) return campaign.run();
    if (*simulate) {
        std::vector<SsdParameter> startValues;
        for (const auto& s : starts) startValues.push_back(parseStartValue(s));
        const auto watchdog = unit.watchdog();
        printSummary(simulateUnit(unit.file, startValues, unit.request(Algorithm::Jacobi)));
    } else if (*runSystem) {
        const auto watchdog = system.watchdog();
        printSummary(runSystemFile(system.file, system.request(parseAlgorithm(algorithm))));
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
        avcosim::cli::installCrashReport();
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
