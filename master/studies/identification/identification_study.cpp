#include "master/studies/identification/identification_study.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/signal/metrics.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/path_identification.hpp"
#include "master/studies/common/plant_paths.hpp"
#include "master/studies/common/study_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace avcosim::master::identification_study {

namespace {

constexpr std::array<std::size_t, 3> kLengths{500, 800, 1000};
// 4 s of response, as Annex B takes impulse(..., 4): beyond it the paths have decayed below 1e-6
// of their energy.
constexpr std::size_t kTrueTaps = 6400;
// Annex B1 identifies the secondary path with mu = 0.3, the others with 0.6.
double stepSizeFor(const PlantPath& path) { return path.key == "secondary" ? 0.3 : 0.6; }
// The a priori error is scored over the last 5000 samples (3.1 s), after convergence.
constexpr std::size_t kErrorWindow = 5000;

std::string percent(double share) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
    return text;
}

double meanSquareTail(const std::vector<double>& x, std::size_t window) {
    return signal::rms(std::span(x).last(window)) * signal::rms(std::span(x).last(window));
}

constexpr double kFs = adaptive::studySampleRate;
constexpr double kStopTime = 30000 / kFs;

// What a path's estimates at every length are plotted and tabulated from.
struct PathCurves {
    std::vector<double> frequencies;  // Hz
    std::vector<std::pair<std::string, std::vector<double>>> impulse, magnitude;  // by column
    std::vector<PlotSeries> error, misalignment;
};

// The true response's row of the energy table: its share in the first 500, 800 and 1000 taps,
// and the taps that hold 99.9 %.
std::string energyRow(const PlantPath& path, const std::vector<double>& truth) {
    std::size_t taps999 = 1;
    while (energyShare(truth, taps999) < 0.999) ++taps999;
    return "| " + path.title + " | " + percent(energyShare(truth, 500)) + " | " + percent(energyShare(truth, 800)) +
           " | " + percent(energyShare(truth, 1000)) + " | " + std::to_string(taps999) + " |\n";
}

// Identifies the path with `length` taps and adds its figures and curves.
void identifyAtLength(const std::filesystem::path& folder, const PlantPath& path, const std::vector<double>& truth,
                      std::size_t length, StudyReport& report, PathCurves& curves) {
    const std::string trueFile = path.key + "_true.json";
    const std::vector<double> truncated(truth.begin(), truth.begin() + std::ptrdiff_t(length));
    const std::string truncatedFile = path.key + "_true_L" + std::to_string(length) + ".json";
    adaptive::writeFirFile(folder / truncatedFile, {truncated, kFs});
    const IdentifiedPath id =
        identifyPath(folder, path, {.length = length, .stepSize = stepSizeFor(path)}, truncatedFile);

    const double vsTruncated = adaptive::misalignmentDb(id.estimate, truncated);
    const double vsFull = adaptive::misalignmentDb(id.estimate, truth);
    const double floor = 10.0 * std::log10(1.0 - energyShare(truth, length));
    const double errorPower = meanSquareTail(id.error, kErrorWindow);
    const double responsePower = meanSquareTail(id.response, kErrorWindow);
    const std::vector<std::string> sources{id.csv, id.estimateFile, trueFile};
    const double from = kStopTime - kErrorWindow / kFs;
    report.addFigure({id.tag + "_misalignment_truncated_db", vsTruncated, "dB",
                      "misalignment vs the true response truncated to " + std::to_string(length) + " taps, " +
                          path.title,
                      sources, 0.0, kStopTime});
    report.addFigure({id.tag + "_misalignment_full_db", vsFull, "dB",
                      "misalignment vs the full true response (" + std::to_string(kTrueTaps) + " taps)", sources, 0.0,
                      kStopTime});
    report.addFigure({id.tag + "_truncation_floor_db", floor, "dB",
                      "energy of the true response beyond " + std::to_string(length) +
                          " taps (best possible misalignment vs the full response)",
                      {trueFile}, 0.0, kStopTime});
    report.addFigure({id.tag + "_error_to_response_db", 10.0 * std::log10(errorPower / responsePower), "dB",
                      "mean square a priori error / mean square response, last 5000 samples", {id.csv}, from,
                      kStopTime});
    curves.impulse.push_back({"L" + std::to_string(length), id.estimate});
    curves.magnitude.push_back({"L" + std::to_string(length) + "_db", magnitudeDb(id.estimate, curves.frequencies, kFs)});
    curves.error.push_back({id.csv, kErrorColumn, "a priori error, L = " + std::to_string(length)});
    curves.misalignment.push_back({id.csv, kMisalignmentColumn, "vs truncated truth, L = " + std::to_string(length)});
}

// <path>_impulse.csv, <path>_magnitude.csv and the path's four plots.
void writeCurves(const std::filesystem::path& folder, const PlantPath& path, const PathCurves& curves,
                 StudyReport& report) {
    std::vector<double> tapTimes(1600);
    for (std::size_t k = 0; k < tapTimes.size(); ++k) tapTimes[k] = double(k) / kFs;
    writeColumns(folder / (path.key + "_impulse.csv"), "time", tapTimes, curves.impulse);
    writeColumns(folder / (path.key + "_magnitude.csv"), "frequency_hz", curves.frequencies, curves.magnitude);

    report.addPlot({path.key + "_error.png", "NLMS a priori error vs time (iteration / 1600), " + path.title,
                    "error [m/s2]", {curves.error[1], curves.error[0]}, 0.0, kStopTime});
    report.addPlot({path.key + "_misalignment.png", "misalignment vs time (iteration / 1600), " + path.title,
                    "misalignment [dB]", curves.misalignment, 0.0, kStopTime});
    std::vector<PlotSeries> impulseSeries{{path.key + "_impulse.csv", "true", "true (ZOH at 1600 Hz)"}};
    for (const std::size_t length : kLengths)
        impulseSeries.push_back(
            {path.key + "_impulse.csv", "L" + std::to_string(length), "NLMS, L = " + std::to_string(length)});
    report.addPlot({path.key + "_impulse.png", "impulse response, estimated vs true, " + path.title,
                    "response per unit input", impulseSeries, 0.0, 0.75});
    std::vector<PlotSeries> magnitudeSeries{{path.key + "_magnitude.csv", "true_db", "true"}};
    for (const std::size_t length : kLengths)
        magnitudeSeries.push_back({path.key + "_magnitude.csv", "L" + std::to_string(length) + "_db",
                                   "NLMS, L = " + std::to_string(length)});
    report.addPlot({path.key + "_magnitude.png", "magnitude response, " + path.title, "|H| [dB]", magnitudeSeries,
                    0.0, 400.0, "frequency [Hz]"});
}

// The path's true response (written as <path>_true.json), its estimates at every length, their
// figures, files and plots; returns the path's row of the energy table.
std::string identifyPathAtEveryLength(const std::filesystem::path& folder, const PlantPath& path,
                                      StudyReport& report) {
    const std::vector<double> truth = trueImpulseResponse(path, kTrueTaps);
    adaptive::writeFirFile(folder / (path.key + "_true.json"), {truth, kFs});
    PathCurves curves;
    for (double f = 0.5; f <= 400.0; f += 0.5) curves.frequencies.push_back(f);
    curves.impulse.push_back({"true", truth});
    curves.magnitude.push_back({"true_db", magnitudeDb(truth, curves.frequencies, kFs)});
    for (const std::size_t length : kLengths) identifyAtLength(folder, path, truth, length, report, curves);
    writeCurves(folder, path, curves, report);
    return energyRow(path, truth);
}

void describe(StudyReport& report, const std::string& energyTable) {
    report.addParagraph(
        "Each path is identified by co-simulation: ThreeCartPlant.fmu (structure adaptive_study: m = 0.1 kg, "
        "k = 5000 N/m, b = 1 N s/m, actuator 100/(s+80), exact zero-order-hold integration, accelerometer noise std "
        "1e-3 m/s2) and NlmsIdentifier.fmu stepped by the master (Jacobi) at 1/1600 s for 30 000 samples (18.75 s). "
        "The identifier plays unit-variance white noise into the path's input (the actuator command u or the "
        "disturbance force d at cart 1) and adapts on the accelerometer it reads back (am2 or am1). Step sizes as "
        "Annex B: 0.3 for the secondary path, 0.6 for the others; regularisation 1e-6. The disturbance force enters "
        "the plant directly: the study's colouring filter 8/(s+10) belongs to the disturbance source, not to these paths.");
    report.addParagraph(
        "True responses: the plant model (core/lti, core/plant) discretised exactly at 1600 Hz (ZOH), 6400 taps "
        "(`<path>_true.json`, truncated copies `<path>_true_L<n>.json`); h[k] is the response k samples after a unit input held over one sample, as "
        "the plant unit reports its outputs at the end of each step: h[0] = 0, and the direct term of d -> am1 (the "
        "force on cart 1 itself, 1/m1) shows in h[1]. Under Jacobi stepping the identifier pairs the response read at "
        "sample n with the excitation held before it, which is the same convention. Each estimate is written by the unit at the end of the run (`<path>_L<n>_estimate.json`).");
    report.addParagraph(
        "The paths ring long (light damping): the share of the true response's energy an FIR of each length can hold "
        "bounds the misalignment against the full response from below (the `truncation_floor_db` figures), whatever "
        "the step size:\n\n" + energyTable);
}

}  // namespace

void runIdentificationStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "identification: NLMS estimates of the four paths of the adaptive-study plant");
    std::string energyTable = "| path | energy in 500 taps | 800 taps | 1000 taps | taps for 99.9 % |\n"
                              "|---|---:|---:|---:|---:|\n";
    for (const PlantPath& path : plantPaths()) energyTable += identifyPathAtEveryLength(folder, path, report);
    describe(report, energyTable);
    report.write();
}

}  // namespace avcosim::master::identification_study
