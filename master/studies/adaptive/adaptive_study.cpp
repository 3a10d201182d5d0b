#include "master/studies/adaptive/adaptive_study.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/signal/welch_psd.hpp"
#include "master/studies/adaptive/control_loops.hpp"
#include "master/studies/adaptive/control_metrics.hpp"
#include "master/studies/adaptive/rls_order_sweep.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/path_identification.hpp"
#include "master/studies/common/study_report.hpp"
#include "master/studies/common/study_systems.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace avcosim::master::adaptive_study {

namespace {

constexpr double kFs = adaptive::studySampleRate;
// Annex C runs 200 frames of 512 samples (64 s) and closes the loop after half of them; here the
// loop is closed at the same 32 s but left to run 160 s more, so that the slowly converging plain
// forms show where they get to (the transform-domain forms settle within seconds).
constexpr LoopTiming kTiming{192.0, 32.0};
constexpr Window kOpenWindow{22.0, 32.0}, kClosedWindow{182.0, 192.0};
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
    std::vector<double> toneTimes;  // s, per tone of the case
    double bestFixedDb = 0.0;
    double secondsPerSample = 0.0;
    std::string csv, psdCsv;
};

// The yardstick's data: the disturbance at the error sensor and the reference the filter should
// act on (disturbance at am1 for the feedforward kinds, the residual's disturbance for feedback),
// computed on the part of the record the closed window and the filter's history need.
double yardstick(const ControlCase& c, const LoopRecord& r, const std::vector<double>& primary,
                 const std::vector<double>& image, const std::vector<double>& secondary) {
    const auto window = inWindow(r.d, kClosedWindow, kFs);
    const std::size_t to = std::size_t(window.data() - r.d.data()) + window.size();
    // Each FIR needs its own length of input before its output is exact.
    const std::size_t history = c.length + primary.size() + image.size() + secondary.size();
    const std::size_t start = to - window.size() - history;
    const auto d = std::span<const double>(r.d).subspan(start, to - start);
    const std::vector<double> target = firFiltered(primary, d);
    const std::vector<double> reference = c.kind == ControllerKind::feedbackFxlms ? target : firFiltered(image, d);
    const std::vector<double> filtered = firFiltered(secondary, reference);
    return bestFixedFilterDb(target, filtered, history, d.size(), secondary, c.length,
                             kSensorNoiseStd * kSensorNoiseStd);
}

Scored score(const std::filesystem::path& folder, const std::string& tag, const ControlCase& c, const LoopRecord& r,
             const std::vector<double>& primary, const std::vector<double>& image,
             const std::vector<double>& secondary) {
    Scored s;
    s.scores = scoreRun(r.am2, r.u, kOpenWindow, kClosedWindow, kTiming.enableTime, kFs);
    s.toneTimes = toneConvergenceTimes(r.am2, c.toneFrequencies, kTiming.enableTime, kClosedWindow, kFs,
                                       std::sqrt(s.scores.residualVarClosed));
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

nlohmann::ordered_json toJson(const ControlCase& c, const Scored& s) {
    nlohmann::ordered_json tones;
    for (std::size_t i = 0; i < s.toneTimes.size(); ++i) tones[fixed(c.toneFrequencies[i], "%g")] = s.toneTimes[i];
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
            {"tone_time_to_3db_s", tones},
            {"psd_csv", s.psdCsv}};
}

// The case on the continuous plant, scored. The forms that rebuild the disturbance as e - S_hat u
// (feedback, transform-domain, RLS) get the long secondary estimate: the 800-tap one's missing
// tail spoils that disturbance.
Scored runContinuous(const std::filesystem::path& folder, const ControlCase& c, const Paths& paths, int noiseSeed) {
    const bool rebuilds = c.kind != ControllerKind::fxlms || c.transformDomain;
    const LoopRecord r = runContinuousLoop(folder, c.key + "_continuous", c, kTiming,
                                           rebuilds ? paths.longSecondaryFile : paths.secondaryFile,
                                           paths.longCouplingFile, noiseSeed);
    return score(folder, c.key + "_continuous", c, r, paths.truth.at("primary"), paths.truth.at("image"),
                 paths.truth.at("secondary"));
}

// The scored runs of one case by loop ("fir", "continuous"); empty for a loop that failed.
using CaseRuns = std::map<std::string, std::optional<Scored>>;

// Runs the case on the FIR models and on the continuous plant. A controller that fails
// (diverges) is reported in failures and in its results, and the other runs go on.
CaseRuns runCase(const std::filesystem::path& folder, const ControlCase& c, const Paths& paths, int noiseSeed,
                 nlohmann::ordered_json& results, std::vector<std::string>& failures) {
    const FirPlant firPlant{paths.model.at("primary"), paths.model.at("secondary"), paths.model.at("coupling"),
                            paths.model.at("image")};
    const PathEstimates firEstimates{paths.model.at("secondary"), paths.model.at("coupling")};
    CaseRuns runs;
    const auto attempt = [&](const std::string& model, auto&& run) {
        try {
            runs[model] = run();
            results[c.key][model] = toJson(c, *runs[model]);
        } catch (const std::exception& e) {
            failures.push_back(c.key + " on the " + model + " loop: " + e.what());
            results[c.key][model] = {{"error", e.what()}};
        }
    };
    attempt("fir", [&] {
        const LoopRecord r = runFirLoop(c, firPlant, firEstimates, kTiming, noiseSeed);
        return score(folder, c.key + "_fir", c, r, firPlant.primary, firPlant.image, firPlant.secondary);
    });
    attempt("continuous", [&] { return runContinuous(folder, c, paths, noiseSeed); });
    return runs;
}

// The case's row of the results table: FIR / continuous side by side.
std::string tableRow(const ControlCase& c, CaseRuns& runs) {
    const auto cell = [&](const std::string& model, auto&& value, const char* format, const char* unit) {
        return runs[model] ? fixed(value(*runs[model]), format) + unit : std::string("failed");
    };
    const auto pair = [&](auto&& value, const char* format, const char* unit) {
        return cell("fir", value, format, unit) + " / " + cell("continuous", value, format, unit);
    };
    const auto attenuation = [](const Scored& s) { return s.scores.attenuationDb; };
    const auto best = [](const Scored& s) { return s.bestFixedDb; };
    return "| " + c.title + " | " + fixed(c.studyAttenuationDb) + " dB | " + pair(attenuation, "%.1f", " dB") + " | " +
           pair(best, "%.1f", " dB") + " | " + pair([](const Scored& s) { return s.scores.timeTo3dB; }, "%.1f", " s") +
           " | " + pair([](const Scored& s) { return s.scores.controlRms; }, "%.3g", "") + " | " +
           pair([](const Scored& s) { return s.secondsPerSample * 1e6; }, "%.2f", " µs") + " |\n";
}

// The case's row of the tone-convergence table.
std::string toneRow(const ControlCase& c, CaseRuns& runs) {
    std::string row = "| " + c.key + " |";
    for (std::size_t i = 0; i < c.toneFrequencies.size(); ++i) {
        const auto tone = [&](const std::string& model) {
            const double t = runs[model] ? runs[model]->toneTimes[i] : -1.0;
            return t < 0.0 ? std::string("–") : fixed(t);
        };
        row += " " + fixed(c.toneFrequencies[i], "%g") + " Hz: " + tone("fir") + " / " + tone("continuous") + ";";
    }
    return row + " |\n";
}

// The residual of each loop that ran, and the PSDs open vs closed.
void plotCase(StudyReport& report, const ControlCase& c, CaseRuns& runs) {
    std::vector<PlotSeries> psd;
    for (const std::string model : {"fir", "continuous"}) {
        if (!runs[model]) continue;
        report.addPlot({c.key + "_" + model + "_am2.png", c.title + ": residual am2, " + model + " loop", "am2 [m/s2]",
                        {{runs[model]->csv, "am2", "am2"}}, 0.0, kTiming.stopTime});
        psd.push_back({runs[model]->psdCsv, "open_db", "open loop, " + model});
        psd.push_back({runs[model]->psdCsv, "closed_db", "closed loop, " + model});
    }
    if (!psd.empty())
        report.addPlot({c.key + "_psd.png", c.title + ": Welch PSD of am2, open vs closed", "PSD [dB re (m/s2)^2/Hz]",
                        psd, 0.0, 100.0, "frequency [Hz]"});
}

void describe(StudyReport& report, const std::string& table, const std::string& toneTable,
              const std::vector<std::string>& failures) {
    report.addParagraph("Attenuation = 10 log10(var(am2) open / var(am2) closed), open window " +
                        fixed(kOpenWindow.from, "%g") + "–" + fixed(kOpenWindow.to, "%g") + " s, closed window " +
                        fixed(kClosedWindow.from, "%g") + "–" + fixed(kClosedWindow.to, "%g") + " s of a " +
                        fixed(kTiming.stopTime, "%g") + " s run, the controller enabled at " +
                        fixed(kTiming.enableTime, "%g") +
                        " s (Annex C closes the loop after 100 frames of 512 samples, 32 s, and stops at 64 s; the "
                        "run is longer here so that the plain forms show where they get to).\n\n" + table);
    report.addParagraph(
        "Disturbance: as Annex C, each multisine (phases drawn from a seed) passed through the colouring 8/(s + 10) "
        "of Annex B2 (Wdist, part of the identified global primary path PgNLMS through which Annex C drives every "
        "disturbance), applied as its exact steady state (each tone scaled by 8/|jw + 10| and delayed by "
        "atan(w/10)); it enters the plant as the force on cart 1. Annex C1's code actually drives its primary path "
        "with white noise (xp = randn, the 24 harmonics it builds are unused); the harmonics are used here, as the "
        "issue states.");
    report.addParagraph(
        "Settings chosen for this plant. Plain forms (as the study ran them): FxLMS 500 taps, feedback FxLMS 800 taps "
        "(Annex C lengths), step normalised by the filtered-reference power, mu = 0.002 (the study's plain steps "
        "2.5e-7 and 1.8e-7 belong to its unit-norm FIR models; mu = 0.01 diverged). They stay far below their best "
        "fixed filters: the step is bounded by the secondary path's 27 Hz resonance, where the filtered reference "
        "carries most of its power, so tones away from the resonances adapt with time constants of hundreds of "
        "seconds (the tone table below). Transform-domain modified forms "
        "(TransformDomainFxLms): the weights act on the sliding DFT of the reference, each bin's step is divided by "
        "its filtered-reference power (averaged over 1 s, floor 1e-3 of the mean bin power), and the error is rebuilt "
        "for the current weights, so the step bound is that of NLMS (mu < 2) instead of one set by the secondary "
        "path's delay and its 27 Hz resonance; mu = 0.5 (a quarter of the bound) gives every bin a time constant of "
        "about 2L samples. Feedforward length 640 = two periods of the 5 Hz fundamental, so that every harmonic sits "
        "on a bin; at the study's 500 they fall between bins and the transform no longer separates them (the 500 row). "
        "Feedback 640 as well, which puts all six of its tones on bins; at Annex C2's 800 (bins 2 Hz apart) 15 Hz "
        "falls between two and the row stayed 3.5 dB below its best fixed filter on the continuous plant (47.1 against "
        "51.0 dB). The transform-domain units take their input in "
        "while the loop is open, so that they start with full transform windows. The feedforward transform-domain "
        "form compensates the coupling u -> am1 (a fast filter closes that loop and goes unstable without it, on "
        "FIR models as on the continuous plant). RLS: the order the sweep above chooses (Annex C3: 70), lambda = "
        "1 (Annex C3), p0 = 1, modified filtered-reference form, fitted by the fast transversal RLS, taking the "
        "reference in while the loop is open so that its first fit has full regressors. FIR loop: the four paths and the secondary-path estimate are the 800-tap NLMS "
        "estimates identified here by co-simulation (as the study's FIR models); the coupling is in the reference "
        "only for the controllers that compensate it (Annex C3 models it; C1 has none). Continuous plant: 800-tap "
        "secondary estimate for the plain FxLMS; the forms that rebuild the disturbance as e - S_hat u (feedback, "
        "transform-domain, RLS) get a 1600-tap estimate (the feedback forms' regenerated reference goes unstable with "
        "the truncated tail); coupling compensation with a 1600-tap estimate; the plain FxLMS takes am1 "
        "as measured, coupling included (as Annex C1). Best fixed filter: the least-squares FIR of the same length "
        "and structure over the closed window (covariance method, regressors from before the window) with the "
        "expected cost of the sensor noise both sensors add (noise variance times the secondary path's "
        "autocorrelation), on the FIR models or, for the continuous plant, the 6400-tap true responses.");
    report.addParagraph("Convergence of each tone:\n\n" + toneTable);
    for (const auto& f : failures) report.addParagraph("Failed: " + f);
}

}  // namespace

void runAdaptiveStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "adaptive: FxLMS, feedback FxLMS and RLS on the continuous plant and on FIR models");
    const Paths paths = identifyAll(folder);

    nlohmann::ordered_json results;
    std::string table =
        "| controller | study (FIR models) | attenuation, FIR / continuous | best fixed filter, FIR / continuous | "
        "time to 3 dB of final, FIR / continuous | control RMS, FIR / continuous | time per sample: controller on "
        "FIR / whole co-simulation |\n|---|---:|---:|---:|---:|---:|---:|\n";
    std::string toneTable = "| controller | seconds after enabling until each tone of am2 stays within 3 dB of its final "
                            "amplitude (or below the noise), FIR / continuous (–: never) |\n|---|---|\n";
    std::vector<std::string> failures;
    const std::vector<ControlCase> cases = controlCases(kDisturbanceSeed);
    // The RLS row's order from a sweep on the continuous plant, each run with the row's noise seed.
    const auto rls = std::find_if(cases.begin(), cases.end(), [](const auto& c) { return c.kind == ControllerKind::rls; });
    const int rlsNoiseSeed = 11 + int(rls - cases.begin());
    const RlsOrderSweep rlsSweep = sweepRlsOrders(
        *rls, {70, 140, 300, 500},
        {adaptive::readFirFile(paths.longSecondaryFile).taps, adaptive::readFirFile(paths.longCouplingFile).taps},
        [&](const ControlCase& c) {
            const Scored s = runContinuous(folder, c, paths, rlsNoiseSeed);
            return SweepRun{s.scores.attenuationDb, s.bestFixedDb, s.scores.timeTo3dB, toJson(c, s)};
        });
    results["rls_order_sweep"] = reportRlsOrderSweep(folder, report, rlsSweep);
    int noiseSeed = 11;
    for (ControlCase c : cases) {
        if (c.kind == ControllerKind::rls) c = rlsAtOrder(c, rlsSweep.chosenOrder, c.key);
        CaseRuns runs = runCase(folder, c, paths, noiseSeed, results, failures);
        table += tableRow(c, runs);
        toneTable += toneRow(c, runs);
        plotCase(report, c, runs);
        ++noiseSeed;
    }
    describe(report, table, toneTable, failures);

    // metrics.json: the per-controller results beside the report's figures.
    for (auto& [key, value] : results.items()) report.setSection(key, value);
    report.setSection("identification", {{"model_length", kModelLength},
                                         {"long_estimate_length", kLongLength},
                                         {"long_coupling_misalignment_db", paths.longCouplingMisalignmentDb},
                                         {"long_secondary_misalignment_db", paths.longSecondaryMisalignmentDb}});
    report.write();
}

}  // namespace avcosim::master::adaptive_study
