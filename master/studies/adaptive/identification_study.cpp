#include "studies/adaptive/identification_study.hpp"

#include "adaptive/fir_file.hpp"
#include "adaptive/misalignment.hpp"
#include "adaptive/unit_support.hpp"
#include "recorder/csv_table.hpp"
#include "signal/metrics.hpp"
#include "studies/adaptive/fir_response.hpp"
#include "studies/adaptive/path_identification.hpp"
#include "studies/adaptive/plant_paths.hpp"
#include "studies/study_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace avcosim::master::adaptive_study {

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

}  // namespace

void runIdentificationStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "identification: NLMS estimates of the four paths of the adaptive-study plant");
    const double fs = adaptive::studySampleRate;
    const double stopTime = 30000 / fs;
    std::string energyTable = "| path | energy in 500 taps | 800 taps | 1000 taps | taps for 99.9 % |\n|---|---:|---:|---:|---:|\n";

    for (const PlantPath& path : plantPaths()) {
        const std::vector<double> truth = trueImpulseResponse(path, kTrueTaps);
        const std::string trueFile = path.key + "_true.json";
        adaptive::writeFirFile(folder / trueFile, {truth, fs});
        std::size_t taps999 = 1;
        while (energyShare(truth, taps999) < 0.999) ++taps999;
        energyTable += "| " + path.title + " | " + percent(energyShare(truth, 500)) + " | " +
                       percent(energyShare(truth, 800)) + " | " + percent(energyShare(truth, 1000)) + " | " +
                       std::to_string(taps999) + " |\n";

        std::vector<std::pair<std::string, std::vector<double>>> impulse{{"true", truth}}, magnitude;
        std::vector<double> frequencies;
        for (double f = 0.5; f <= 400.0; f += 0.5) frequencies.push_back(f);
        magnitude.push_back({"true_db", magnitudeDb(truth, frequencies, fs)});
        std::vector<PlotSeries> errorSeries, misalignmentSeries;

        for (const std::size_t length : kLengths) {
            const std::vector<double> truncated(truth.begin(), truth.begin() + std::ptrdiff_t(length));
            const std::string truncatedFile = path.key + "_true_L" + std::to_string(length) + ".json";
            adaptive::writeFirFile(folder / truncatedFile, {truncated, fs});
            const IdentifiedPath id = identifyPath(
                folder, path, {.length = length, .stepSize = stepSizeFor(path)}, truncatedFile);

            const double vsTruncated = adaptive::misalignmentDb(id.estimate, truncated);
            const double vsFull = adaptive::misalignmentDb(id.estimate, truth);
            const double floor = 10.0 * std::log10(1.0 - energyShare(truth, length));
            const CsvTable table = CsvTable::read(folder / id.csv);
            const double errorPower = meanSquareTail(table.column(kErrorColumn), kErrorWindow);
            const double responsePower = meanSquareTail(table.column("plant." + path.output), kErrorWindow);
            const std::vector<std::string> sources{id.csv, id.estimateFile, trueFile};
            const double from = stopTime - kErrorWindow / fs;
            report.addFigure({id.tag + "_misalignment_truncated_db", vsTruncated, "dB",
                              "misalignment vs the true response truncated to " + std::to_string(length) +
                                  " taps, " + path.title, sources, 0.0, stopTime});
            report.addFigure({id.tag + "_misalignment_full_db", vsFull, "dB",
                              "misalignment vs the full true response (" + std::to_string(kTrueTaps) + " taps)",
                              sources, 0.0, stopTime});
            report.addFigure({id.tag + "_truncation_floor_db", floor, "dB",
                              "energy of the true response beyond " + std::to_string(length) +
                                  " taps (best possible misalignment vs the full response)",
                              {trueFile}, 0.0, stopTime});
            report.addFigure({id.tag + "_error_to_response_db", 10.0 * std::log10(errorPower / responsePower), "dB",
                              "mean square a priori error / mean square response, last 5000 samples",
                              {id.csv}, from, stopTime});
            impulse.push_back({"L" + std::to_string(length), id.estimate});
            magnitude.push_back({"L" + std::to_string(length) + "_db", magnitudeDb(id.estimate, frequencies, fs)});
            errorSeries.push_back({id.csv, kErrorColumn, "a priori error, L = " + std::to_string(length)});
            misalignmentSeries.push_back({id.csv, kMisalignmentColumn, "vs truncated truth, L = " + std::to_string(length)});
        }

        std::vector<double> tapTimes(1600);
        for (std::size_t k = 0; k < tapTimes.size(); ++k) tapTimes[k] = double(k) / fs;
        writeColumns(folder / (path.key + "_impulse.csv"), "time", tapTimes, impulse);
        writeColumns(folder / (path.key + "_magnitude.csv"), "frequency_hz", frequencies, magnitude);

        report.addPlot({path.key + "_error.png", "NLMS a priori error vs time (iteration / 1600), " + path.title,
                        "error [m/s2]", {errorSeries[1], errorSeries[0]}, 0.0, stopTime});
        report.addPlot({path.key + "_misalignment.png", "misalignment vs time (iteration / 1600), " + path.title,
                        "misalignment [dB]", misalignmentSeries, 0.0, stopTime});
        std::vector<PlotSeries> impulseSeries{{path.key + "_impulse.csv", "true", "true (ZOH at 1600 Hz)"}};
        for (const std::size_t length : kLengths)
            impulseSeries.push_back({path.key + "_impulse.csv", "L" + std::to_string(length),
                                     "NLMS, L = " + std::to_string(length)});
        report.addPlot({path.key + "_impulse.png", "impulse response, estimated vs true, " + path.title,
                        "response per unit input", impulseSeries, 0.0, 0.75});
        std::vector<PlotSeries> magnitudeSeries{{path.key + "_magnitude.csv", "true_db", "true"}};
        for (const std::size_t length : kLengths)
            magnitudeSeries.push_back({path.key + "_magnitude.csv", "L" + std::to_string(length) + "_db",
                                       "NLMS, L = " + std::to_string(length)});
        report.addPlot({path.key + "_magnitude.png",
                        "magnitude response, " + path.title,
                        "|H| [dB]", magnitudeSeries, 0.0, 400.0, "frequency [Hz]"});
    }

    report.addParagraph(
        "Each path is identified by co-simulation: ThreeCartPlant.fmu (structure adaptive_study: m = 0.1 kg, "
        "k = 5000 N/m, b = 1 N s/m, actuator 100/(s+80), exact zero-order-hold integration, accelerometer noise std "
        "1e-3 m/s2) and NlmsIdentifier.fmu stepped by the master (Jacobi) at 1/1600 s for 30 000 samples (18.75 s). "
        "The identifier plays unit-variance white noise into the path's input (the actuator command u or the "
        "disturbance force d at cart 1) and adapts on the accelerometer it reads back (am2 or am1). Step sizes as "
        "Annex B: 0.3 for the secondary path, 0.6 for the others; regularisation 1e-6. The disturbance force enters "
        "the plant directly: the study's colouring filter 8/(s+10) belongs to the disturbance source, not to these paths.");
    report.addParagraph(
        "True responses: the plant model (core/lti, fmu_plant/model) discretised exactly at 1600 Hz (ZOH), 6400 taps "
        "(`<path>_true.json`, truncated copies `<path>_true_L<n>.json`); h[k] is the response k samples after a unit input held over one sample, as "
        "the plant unit reports its outputs at the end of each step: h[0] = 0, and the direct term of d -> am1 (the "
        "force on cart 1 itself, 1/m1) shows in h[1]. Under Jacobi stepping the identifier pairs the response read at "
        "sample n with the excitation held before it, which is the same convention. Each estimate is written by the unit at the end of the run (`<path>_L<n>_estimate.json`).");
    report.addParagraph(
        "The paths ring long (light damping): the share of the true response's energy an FIR of each length can hold "
        "bounds the misalignment against the full response from below (the `truncation_floor_db` figures), whatever "
        "the step size:\n\n" + energyTable);
    report.write();
}

}  // namespace avcosim::master::adaptive_study
