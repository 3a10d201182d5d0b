#include "studies/adaptive/adaptive_study.hpp"

#include "adaptive/misalignment.hpp"
#include "adaptive/unit_support.hpp"
#include "signal/welch_psd.hpp"
#include "studies/adaptive/control_loops.hpp"
#include "studies/adaptive/control_metrics.hpp"
#include "studies/adaptive/fir_response.hpp"
#include "studies/adaptive/path_identification.hpp"
#include "studies/adaptive/study_systems.hpp"
#include "studies/study_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>

namespace avcosim::master::adaptive_study {

namespace {

constexpr double kFs = adaptive::studySampleRate;
// Annex C runs 200 frames of 512 samples (64 s) and closes the loop after half of them.
constexpr LoopTiming kTiming{64.0, 32.0};
constexpr Window kOpenWindow{22.0, 32.0}, kClosedWindow{54.0, 64.0};
constexpr std::size_t kTrueTaps = 6400;
constexpr std::size_t kModelLength = 800;      // FIR models and secondary-path estimates, as Annex B
constexpr std::size_t kLongLength = 1600;      // estimates closing loops on the continuous plant
constexpr std::size_t kPsdSegment = 4096;
constexpr std::uint64_t kDisturbanceSeed = 5;

std::string fixed(double v, const char* format = "%.1f") {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

std::vector<double> psdDb(std::span<const double> x) {
    std::vector<double> db = signal::welchPsd(x, kFs, kPsdSegment).density;
    for (double& v : db) v = 10.0 * std::log10(v);
    return db;
}

struct Paths {
    std::map<std::string, std::vector<double>> truth, model;  // by path key
    std::string secondaryFile, longSecondaryFile, longCouplingFile;  // absolute estimate files
    double longSecondaryMisalignmentDb = 0.0, longCouplingMisalignmentDb = 0.0;
};

Paths identifyAll(const std::filesystem::path& folder) {
    Paths p;
    for (const PlantPath& path : plantPaths()) {
        p.truth[path.key] = trueImpulseResponse(path, kTrueTaps);
        const IdentifiedPath id = identifyPath(
            folder, path, {.length = kModelLength, .stepSize = path.key == "secondary" ? 0.3 : 0.6}, "");
        p.model[path.key] = id.estimate;
        if (path.key == "secondary") p.secondaryFile = (folder / id.estimateFile).string();
    }
    // The tail beyond 800 taps of a path a controller closes a loop through (coupling for the
    // compensated RLS, secondary for the regenerated reference of feedback FxLMS) can destabilise
    // that loop on the continuous plant: longer estimates, with twice the samples to converge.
    const auto identifyLong = [&](const std::string& key, double stepSize, std::string& file, double& misalignment) {
        const IdentifiedPath id =
            identifyPath(folder, plantPath(key), {.length = kLongLength, .samples = 60000, .stepSize = stepSize}, "");
        file = (folder / id.estimateFile).string();
        misalignment = adaptive::misalignmentDb(id.estimate, p.truth[key]);
    };
    identifyLong("coupling", 0.6, p.longCouplingFile, p.longCouplingMisalignmentDb);
    identifyLong("secondary", 0.3, p.longSecondaryFile, p.longSecondaryMisalignmentDb);
    return p;
}

struct Scored {
    ControlScores scores;
    double bestFixedDb = 0.0;
    double secondsPerSample = 0.0;
    std::string csv, psdCsv;
};

// The yardstick's data: the disturbance at the error sensor and the reference the filter should
// act on (disturbance at am1 for the feedforward kinds, the residual's disturbance for feedback).
double yardstick(const ControlCase& c, const LoopRecord& r, const std::vector<double>& primary,
                 const std::vector<double>& image, const std::vector<double>& secondary) {
    const std::vector<double> target = firFiltered(primary, r.d);
    const std::vector<double> reference = c.kind == ControllerKind::feedbackFxlms ? target : firFiltered(image, r.d);
    const std::vector<double> filtered = firFiltered(secondary, reference);
    return bestFixedFilterDb(inWindow(target, kClosedWindow, kFs), inWindow(filtered, kClosedWindow, kFs), c.length,
                             kSensorNoiseStd * kSensorNoiseStd);
}

Scored score(const std::filesystem::path& folder, const std::string& tag, const ControlCase& c, const LoopRecord& r,
             const std::vector<double>& primary, const std::vector<double>& image,
             const std::vector<double>& secondary) {
    Scored s;
    s.scores = scoreRun(r.am2, r.u, kOpenWindow, kClosedWindow, kTiming.enableTime, kFs);
    s.bestFixedDb = yardstick(c, r, primary, image, secondary);
    s.secondsPerSample = r.secondsPerSample;
    s.csv = tag + ".csv";
    writeLoopCsv(folder / s.csv, r);
    s.psdCsv = tag + "_psd.csv";
    const auto spectrum = signal::welchPsd(inWindow(r.am2, kOpenWindow, kFs), kFs, kPsdSegment);
    writeColumns(folder / s.psdCsv, "frequency_hz", spectrum.frequencyHz,
                 {{"open_db", psdDb(inWindow(r.am2, kOpenWindow, kFs))},
                  {"closed_db", psdDb(inWindow(r.am2, kClosedWindow, kFs))}});
    return s;
}

nlohmann::ordered_json toJson(const Scored& s) {
    return {{"attenuation_db", s.scores.attenuationDb},
            {"residual_var_open", s.scores.residualVarOpen},
            {"residual_var_closed", s.scores.residualVarClosed},
            {"csv", s.csv},
            {"open_window", {kOpenWindow.from, kOpenWindow.to}},
            {"closed_window", {kClosedWindow.from, kClosedWindow.to}},
            {"enable_time", kTiming.enableTime},
            {"time_to_3db_s", s.scores.timeTo3dB},
            {"control_rms", s.scores.controlRms},
            {"seconds_per_sample", s.secondsPerSample},
            {"best_fixed_filter_db", s.bestFixedDb},
            {"psd_csv", s.psdCsv}};
}

}  // namespace

void runAdaptiveStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "adaptive: FxLMS, feedback FxLMS and RLS on the continuous plant and on FIR models");
    const Paths paths = identifyAll(folder);
    const FirPlant firPlant{paths.model.at("primary"), paths.model.at("secondary"), paths.model.at("coupling"),
                            paths.model.at("image")};
    const PathEstimates firEstimates{paths.model.at("secondary"), paths.model.at("coupling")};

    nlohmann::ordered_json results;
    std::string table =
        "| controller | study (FIR models) | attenuation, FIR / continuous | best fixed filter, FIR / continuous | "
        "time to 3 dB of final, FIR / continuous | control RMS, FIR / continuous | time per sample: controller on "
        "FIR / whole co-simulation |\n|---|---:|---:|---:|---:|---:|---:|\n";
    std::vector<std::string> failures;
    int noiseSeed = 11;
    for (const ControlCase& c : controlCases(kDisturbanceSeed)) {
        // A controller that fails (diverges) is reported, and the other runs go on.
        std::map<std::string, std::optional<Scored>> runs;
        const auto attempt = [&](const std::string& model, auto&& run) {
            try {
                runs[model] = run();
                results[c.key][model] = toJson(*runs[model]);
            } catch (const std::exception& e) {
                failures.push_back(c.key + " on the " + model + " loop: " + e.what());
                results[c.key][model] = {{"error", e.what()}};
            }
        };
        attempt("fir", [&] {
            const LoopRecord r = runFirLoop(c, firPlant, firEstimates, kTiming, noiseSeed);
            return score(folder, c.key + "_fir", c, r, firPlant.primary, firPlant.image, firPlant.secondary);
        });
        attempt("continuous", [&] {
            const bool feedback = c.kind == ControllerKind::feedbackFxlms;
            const LoopRecord r = runContinuousLoop(folder, c.key + "_continuous", c, kTiming,
                                                   feedback ? paths.longSecondaryFile : paths.secondaryFile,
                                                   paths.longCouplingFile, noiseSeed);
            return score(folder, c.key + "_continuous", c, r, paths.truth.at("primary"), paths.truth.at("image"),
                         paths.truth.at("secondary"));
        });
        const auto cell = [&](const std::string& model, auto&& value, const char* format, const char* unit) {
            return runs[model] ? fixed(value(*runs[model]), format) + unit : std::string("failed");
        };
        const auto pair = [&](auto&& value, const char* format, const char* unit) {
            return cell("fir", value, format, unit) + " / " + cell("continuous", value, format, unit);
        };
        const auto attenuation = [](const Scored& s) { return s.scores.attenuationDb; };
        const auto best = [](const Scored& s) { return s.bestFixedDb; };
        table += "| " + c.title + " | " + fixed(c.studyAttenuationDb) + " dB | " + pair(attenuation, "%.1f", " dB") +
                 " | " + pair(best, "%.1f", " dB") + " | " +
                 pair([](const Scored& s) { return s.scores.timeTo3dB; }, "%.1f", " s") + " | " +
                 pair([](const Scored& s) { return s.scores.controlRms; }, "%.3g", "") + " | " +
                 pair([](const Scored& s) { return s.secondsPerSample * 1e6; }, "%.2f", " µs") + " |\n";

        std::vector<PlotSeries> psd;
        for (const std::string model : {"fir", "continuous"}) {
            if (!runs[model]) continue;
            report.addPlot({c.key + "_" + model + "_am2.png", c.title + ": residual am2, " + model + " loop",
                            "am2 [m/s2]", {{runs[model]->csv, "am2", "am2"}}, 0.0, kTiming.stopTime});
            psd.push_back({runs[model]->psdCsv, "open_db", "open loop, " + model});
            psd.push_back({runs[model]->psdCsv, "closed_db", "closed loop, " + model});
        }
        if (!psd.empty())
            report.addPlot({c.key + "_psd.png",
                            c.title + ": Welch PSD of am2, open vs closed (horizontal axis: frequency in Hz, 0-100)",
                            "PSD [dB re (m/s2)^2/Hz]", psd, 0.0, 100.0});
        ++noiseSeed;
    }

    report.addParagraph("Attenuation = 10 log10(var(am2) open / var(am2) closed), open window " +
                        fixed(kOpenWindow.from, "%g") + "–" + fixed(kOpenWindow.to, "%g") + " s, closed window " +
                        fixed(kClosedWindow.from, "%g") + "–" + fixed(kClosedWindow.to, "%g") +
                        " s of a 64 s run, the controller enabled at 32 s (Annex C: 200 frames of 512 samples, "
                        "control from frame 101).\n\n" + table);
    report.addParagraph(
        "Settings chosen for this plant: FxLMS 500 taps and feedback FxLMS 800 taps (Annex C lengths) with the step "
        "normalised by the filtered-reference power, mu = 0.002 (the study's plain steps 2.5e-7 and 1.8e-7 belong to its "
        "unit-norm FIR models; mu = 0.01 diverged in two of the loops); RLS 70 taps, lambda = 1 (Annex C3), p0 = 1 in the "
        "modified filtered-reference form. FIR loop: the four paths and the controllers' secondary-path estimate are "
        "the 800-tap NLMS estimates identified here by co-simulation (as the study's FIR models). Continuous plant: "
        "the controllers get the same 800-tap secondary estimate, except feedback FxLMS, whose regenerated reference "
        "goes unstable with it (the truncated tail closes a loop) and gets a 1600-tap estimate; RLS compensates the "
        "coupling with a 1600-tap estimate. FxLMS takes am1 as measured (coupling included, uncompensated, as Annex C1). "
        "Best fixed filter: least squares (autocorrelation method, ridge 1e-9) of the same length on the disturbance "
        "part of the closed window, acting on the disturbance's image at am1 (feedback: on the disturbance at am2) "
        "through the secondary path (FIR model, or the 6400-tap true response for the continuous plant), sensor noise "
        "variance added on both sides; being an approximation with a tiny ridge it is not a strict bound.");
    for (const auto& f : failures) report.addParagraph("Failed: " + f);
    report.write();

    // metrics.json: the per-controller results beside the report's figures.
    nlohmann::ordered_json metrics;
    std::ifstream(folder / "metrics.json") >> metrics;
    for (auto& [key, value] : results.items()) metrics[key] = value;
    metrics["identification"] = {{"model_length", kModelLength},
                                 {"long_estimate_length", kLongLength},
                                 {"long_coupling_misalignment_db", paths.longCouplingMisalignmentDb},
                                 {"long_secondary_misalignment_db", paths.longSecondaryMisalignmentDb}};
    std::ofstream(folder / "metrics.json") << metrics.dump(2) << '\n';
}

}  // namespace avcosim::master::adaptive_study
