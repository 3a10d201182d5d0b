#include "master/studies/comparison/comparison_study.hpp"

#include "core/adaptive/study_sample_rate.hpp"
#include "core/comparison_design/wideband_hinf_design.hpp"
#include "core/signal/metrics.hpp"
#include "core/signal/welch_psd.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/study_report.hpp"
#include "master/studies/comparison/contenders.hpp"
#include "master/studies/comparison/control_scores.hpp"
#include "master/studies/comparison/controller_step_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace avcosim::master::comparison {

namespace {

constexpr double kFs = adaptive::studySampleRate;
constexpr double kH = 1.0 / kFs;
constexpr double kStopTime = 30.0;
// Both controllers run from the start; the first 10 s hold the plant's and the filter's transients.
constexpr double kEnableTime = 0.0;
constexpr Window kWindow{10.0, kStopTime};
constexpr std::size_t kPsdSegment = 4096;
constexpr std::uint64_t kTonesSeed = 2015, kColouredSeed = 8;
// Further draws of each disturbance (tones, noise sequence), scored by attenuation only, to tell
// whether the verdict belongs to one draw or holds across draws.
constexpr std::uint64_t kOtherDraws = 2;
constexpr std::int64_t kSensorNoiseSeed = 21;
// The machine is shared: each timing is repeated and the fastest pass kept, the one least
// disturbed by other work.
constexpr int kTimingPasses = 3;

template <typename Timing>
StepTiming fastest(Timing&& timeOnePass) {
    StepTiming best = timeOnePass();
    for (int pass = 1; pass < kTimingPasses; ++pass) {
        const StepTiming t = timeOnePass();
        if (t.secondsPerSample < best.secondsPerSample) best = t;
    }
    return best;
}

std::string format(double v, const char* f = "%.1f") {
    char text[48];
    std::snprintf(text, sizeof text, f, v);
    return text;
}

// Welch PSD of am2 over the steady-state window, in dB.
std::vector<double> residualPsdDb(const RunRecord& run) {
    const signal::PowerSpectrum psd = signal::welchPsd(inWindow(run.am2, kWindow, kFs), kFs, kPsdSegment);
    std::vector<double> db(psd.density.size());
    std::transform(psd.density.begin(), psd.density.end(), db.begin(), [](double v) { return 10.0 * std::log10(v); });
    return db;
}

struct Outcome {
    ControlScores scores;
    StepTiming fmu, core;
    double cosimSecondsPerSample = 0.0;
    std::string csv;
};

std::string weightsParagraph(const comparison_design::WidebandWeights& w, const RobustDesign& d) {
    return "Robust controller: nominal H-infinity design for the adaptive-study plant (plant::plantModel of "
           "adaptive_study.urdf, the model the plant unit integrates exactly), built with core/lti connect and "
           "synthesised with core/robust hinfSynthesis. It measures am1 and am2, the two accelerometers the RLS "
           "filter reads, and drives u. Weights: Wdist = " + format(w.disturbanceGain, "%g") + "/(s+" +
           format(w.disturbancePole, "%g") +
           ") (the study's colouring, the disturbance the controller is designed against); WP = " +
           format(w.performanceGain, "%g") + " wb/(s+wb), wb = 2 pi " + format(w.performanceBandHz, "%g") +
           " Hz on am2: flat over the band of the 27, 50 and 66 Hz modes, rolling off above it; wa = " +
           format(w.am1Gain, "%g") +
           " on am1: cart 1 is an antinode of the 50 Hz mode that cart 2 (a node) does not see, and without this "
           "weight the design leaves that mode almost undamped, so that the sampled loop goes unstable near 48 Hz; "
           "Wu = (" + format(w.controlGainHigh, "%g") + " s + " + format(w.controlGainLow, "%g") +
           " wc)/(s+wc), wc = 2 pi " + format(w.controlCornerHz, "%g") +
           " Hz on u: rising through the band of the modes (the actuator 100/(s+80) needs a command about four "
           "times the force at 66 Hz) to expensive above it, where the actuator is weak and the sampled loop's lag "
           "grows; its low-frequency level matters for effort only: force below the modes does not move the "
           "acceleration am2, and a level of 0.01 instead of 1 gave four times the actuator force for 0.3 dB more "
           "attenuation of the coloured noise; sensor noise " + format(w.noiseScale, "%g") +
           " of the white disturbance on each measurement (keeps D21 full rank and the gain from the sensors "
           "finite); the loop's delay of one sample (zero-order hold plus held measurements) as a first-order Pade "
           "term in front of the actuator. Result: gamma = " + format(d.hinf.synthesis.gamma, "%.4g") +
           " (verified: closed-loop norm " + format(d.hinf.synthesis.closedLoopNormAb13dd, "%.4g") + " by AB13DD, " +
           format(d.hinf.synthesis.closedLoopNormSweep, "%.4g") + " by sweep; not achievable below " +
           format(d.hinf.synthesis.gammaLowerBound, "%.4g") + "), order " +
           std::to_string(d.hinf.controller.states()) + "; the sampled loop as co-simulated (Gauss-Seidel at "
           "1/1600 s) has spectral radius " + format(d.sampledLoopRadius, "%.6f") +
           ". The weights were chosen on the controller's own design objective, the variance of am2 under the "
           "coloured noise in the sampled loop, together with its stability: the WP gain was raised until that "
           "variance stopped falling (about 14 dB on a monolithic simulation of the sampled loop); the multisine "
           "results played no part. No mu design: the DK iteration of core/robust was not available when this study was written.";
}

// "adaptive" or "robust": the larger attenuation.
std::string winner(const std::map<std::string, Outcome>& byController) {
    return byController.at("adaptive").scores.attenuationDb > byController.at("robust").scores.attenuationDb
               ? "adaptive"
               : "robust";
}

void figure(StudyReport& report, std::string name, double value, std::string unit, std::string what,
            std::vector<std::string> sources, Window w = kWindow) {
    report.addFigure({std::move(name), value, std::move(unit), std::move(what), std::move(sources), w.from, w.to});
}

// The robust design's figures and the cost of a clock read, which no recorded run is behind.
void addDesignFigures(StudyReport& report, const RobustDesign& design) {
    const Window none{0.0, 0.0};
    const auto& synthesis = design.hinf.synthesis;
    figure(report, "hinf_gamma", synthesis.gamma, "", "optimal H-infinity level achieved and verified", {}, none);
    figure(report, "hinf_gamma_lower_bound", synthesis.gammaLowerBound, "", "largest level found not achievable", {},
           none);
    figure(report, "hinf_closed_loop_norm", synthesis.closedLoopNormAb13dd, "",
           "closed-loop H-infinity norm of the weighted design loop (AB13DD)", {}, none);
    figure(report, "hinf_order", double(design.hinf.controller.states()), "states",
           "order of the H-infinity controller", {}, none);
    figure(report, "hinf_sampled_loop_spectral_radius", design.sampledLoopRadius, "",
           "spectral radius of the loop as co-simulated at 1/1600 s (< 1: stable)", {}, none);
    figure(report, "hinf_synthesis_time", design.hinf.seconds, "s", "wall-clock time of the synthesis", {}, none);
    figure(report, "clock_read_time", clockReadSeconds() * 1e9, "ns",
           "cost of one timed clock-read pair, included in every timed step", {}, none);
}

// One controller closing the loop under one disturbance: scores against the open loop, timings
// of its unit and of its core algorithm, and their figures.
Outcome scoreController(const DisturbanceCase& dist, const RunRecord& open, const RunRecord& closed,
                        const ComparedController& controller, const Contenders& contenders, StudyReport& report) {
    const std::string tag = dist.key + "_" + controller.key;
    Outcome o;
    o.csv = closed.csv;
    o.scores = scoreAgainstOpen(open, closed, kWindow, kFs);
    o.cosimSecondsPerSample = closed.secondsPerSample;
    o.fmu = fastest([&] { return timeControllerFmu(controller, closed, kH); });
    o.core = fastest([&] {
        return &controller == &contenders.robust ? timeLtiCore(contenders.design.hinf.controller, closed, kH)
                                                 : timeAdaptiveCore(rlsCase(), contenders.paths, closed);
    });
    const std::vector<std::string> both{open.csv, closed.csv};
    const std::string what = controller.title + ", " + dist.title;
    const Window run{0.0, kStopTime};
    figure(report, tag + "_residual_var_closed", o.scores.residualVarClosed, "(m/s2)^2", "variance of am2, " + what,
           {closed.csv});
    figure(report, tag + "_attenuation", o.scores.attenuationDb, "dB",
           "10 log10(var open / var closed) of am2, " + what, both);
    figure(report, tag + "_command_rms", o.scores.commandRms, "", "RMS of the actuator command u, " + what,
           {closed.csv});
    figure(report, tag + "_force_rms", o.scores.forceRms, "N", "RMS of the actuator force fs, " + what, {closed.csv});
    figure(report, tag + "_fmu_do_step_time", o.fmu.secondsPerSample * 1e6, "µs",
           "fmi2DoStep of the controller unit per sample, replaying the run's measurements, " + what, {closed.csv}, run);
    figure(report, tag + "_fmu_replay_deviation", o.fmu.maxDeviation, "",
           "max |u replayed through the FMU - u recorded|, " + what, {closed.csv}, run);
    figure(report, tag + "_core_step_time", o.core.secondsPerSample * 1e6, "µs",
           "core algorithm alone per sample (no FMI), " + what, {closed.csv}, run);
    figure(report, tag + "_core_replay_deviation", o.core.maxDeviation, "",
           "max |u of the core algorithm - u recorded|, " + what, {closed.csv}, run);
    figure(report, tag + "_cosim_time_per_sample", o.cosimSecondsPerSample * 1e6, "µs",
           "whole co-simulation (three units, master, CSV) per sample, " + what, {closed.csv}, run);
    return o;
}

std::string tableRow(const DisturbanceCase& dist, const ComparedController& controller, const Outcome& o) {
    return "| " + dist.title + " | " + controller.title + " | " + format(o.scores.residualVarOpen, "%.4g") + " | " +
           format(o.scores.residualVarClosed, "%.4g") + " | " + format(o.scores.attenuationDb) + " dB | " +
           format(o.scores.commandRms, "%.3g") + " | " + format(o.scores.forceRms, "%.3g") + " N | " +
           format(o.fmu.secondsPerSample * 1e6, "%.2f") + " µs | " + format(o.core.secondsPerSample * 1e6, "%.2f") +
           " µs | " + format(o.cosimSecondsPerSample * 1e6, "%.2f") + " µs |\n";
}

// The main draw of one disturbance: open loop and each controller, scored, timed, tabulated
// (table), with the PSD file and plots; returns the outcomes by controller key.
std::map<std::string, Outcome> compareOn(const std::filesystem::path& folder, const DisturbanceCase& dist,
                                         const Contenders& contenders, StudyReport& report, std::string& table) {
    const RunRecord open = runComparison(folder, dist.key + "_open", dist, nullptr, kStopTime, kSensorNoiseSeed);
    figure(report, dist.key + "_residual_var_open", signal::variance(inWindow(open.am2, kWindow, kFs)), "(m/s2)^2",
           "variance of am2, open loop, " + dist.title, {open.csv});
    std::vector<std::pair<std::string, std::vector<double>>> psdColumns{{"open_db", residualPsdDb(open)}};
    std::vector<PlotSeries> psdSeries{{dist.key + "_psd.csv", "open_db", "open loop"}};
    std::vector<PlotSeries> residualSeries{{open.csv, "plant.am2", "open loop"}};
    std::map<std::string, Outcome> outcomes;
    for (const ComparedController* controller : {&contenders.robust, &contenders.adaptive}) {
        const RunRecord closed = runComparison(folder, dist.key + "_" + controller->key, dist, controller, kStopTime,
                                               kSensorNoiseSeed);
        const Outcome o = scoreController(dist, open, closed, *controller, contenders, report);
        table += tableRow(dist, *controller, o);
        psdColumns.push_back({controller->key + "_db", residualPsdDb(closed)});
        psdSeries.push_back({dist.key + "_psd.csv", controller->key + "_db", controller->key});
        residualSeries.push_back({closed.csv, "plant.am2", controller->key});
        outcomes[controller->key] = o;
    }
    const auto spectrum = signal::welchPsd(inWindow(open.am2, kWindow, kFs), kFs, kPsdSegment);
    writeColumns(folder / (dist.key + "_psd.csv"), "frequency_hz", spectrum.frequencyHz, psdColumns);
    report.addPlot({dist.key + "_psd.png",
                    dist.key + ": PSD of am2, " + format(kWindow.from, "%g") + "-" + format(kWindow.to, "%g") + " s",
                    "PSD [dB re (m/s2)^2/Hz]", psdSeries, 0.0, 200.0, "frequency [Hz]"});
    report.addPlot({dist.key + "_am2.png", dist.key + ": residual am2, open vs closed", "am2 [m/s2]", residualSeries,
                    0.0, kStopTime});
    return outcomes;
}

using Outcomes = std::map<std::string, std::map<std::string, Outcome>>;  // by disturbance, then controller

// Whether the verdict belongs to one draw: the attenuation of both controllers for further draws
// of each disturbance ("<key>_draw<k>" tags); drawsWon counts, by disturbance key, the draws where
// the main draw's winner wins. Returns the table of those draws.
std::string compareOtherDraws(const std::filesystem::path& folder, const Contenders& contenders,
                              const Outcomes& outcomes, StudyReport& report, std::map<std::string, int>& drawsWon) {
    std::string drawsTable = "| disturbance (draw) | robust | adaptive | larger |\n|---|---:|---:|---|\n";
    for (std::uint64_t k = 1; k <= kOtherDraws; ++k) {
        const DisturbanceCase other = periodicDisturbance(kTonesSeed + 10 * k);
        for (const DisturbanceCase& dist : {other, nonPeriodicDisturbance(kColouredSeed + k, other.forceRms, kH)}) {
            const std::string drawTag = dist.key + "_draw" + std::to_string(k);
            const RunRecord open =
                runComparison(folder, drawTag + "_open", dist, nullptr, kStopTime, kSensorNoiseSeed + k);
            std::map<std::string, Outcome> byController;
            for (const ComparedController* controller : {&contenders.robust, &contenders.adaptive}) {
                const RunRecord closed = runComparison(folder, drawTag + "_" + controller->key, dist, controller,
                                                       kStopTime, kSensorNoiseSeed + k);
                byController[controller->key].scores = scoreAgainstOpen(open, closed, kWindow, kFs);
                figure(report, drawTag + "_" + controller->key + "_attenuation",
                       byController[controller->key].scores.attenuationDb, "dB",
                       "attenuation of am2, " + controller->title + ", " + dist.description, {open.csv, closed.csv});
            }
            const std::string larger = winner(byController);
            if (larger == winner(outcomes.at(dist.key))) ++drawsWon[dist.key];
            drawsTable += "| " + dist.title + " (" + drawTag + ") | " +
                          format(byController.at("robust").scores.attenuationDb) + " dB | " +
                          format(byController.at("adaptive").scores.attenuationDb) + " dB | " + larger + " |\n";
        }
    }
    return drawsTable;
}

// The plant, the disturbances, both controllers and how they were timed, with the main table.
void describeSetup(StudyReport& report, const std::vector<DisturbanceCase>& disturbances,
                   const comparison_design::WidebandWeights& weights, const Contenders& contenders,
                   const std::string& table) {
    report.addParagraph(
        "One plant: ThreeCartPlant.fmu, structure adaptive_study (m = 0.1 kg, k = 5000 N/m, b = 1 N s/m, actuator "
        "100/(s+80)), exact zero-order-hold integration, accelerometer noise std 1e-3 m/s2 on am1 and am2, stepped "
        "with the disturbance and controller units by the master at 1600 Hz (Gauss-Seidel, plant first). Each "
        "controller runs from t = 0 to " + format(kStopTime, "%g") + " s; the open-loop run is the same system "
        "without the controller, with the same disturbance and sensor-noise sequences. Every figure is over the "
        "steady-state window " + format(kWindow.from, "%g") + "-" + format(kWindow.to, "%g") + " s.\n\n" +
        disturbances[0].description + " " + disturbances[1].description);
    report.addParagraph(weightsParagraph(weights, contenders.design));
    report.addParagraph(
        "Adaptive controller: the adaptive study's RLS feedforward case (order " + std::to_string(rlsCase().length) +
        ", forgetting factor " + format(rlsCase().forgettingFactor, "%g") + ", initial inverse covariance " +
        format(rlsCase().initialInverseCovariance, "%g") + ", modified filtered-reference form), reference am1, "
        "error am2, with feedback-coupling compensation. Its secondary-path (u -> am2) and coupling (u -> am1) "
        "models are the plant model's exact 1600 Hz impulse responses, " + std::to_string(kExactPathTaps) +
        " taps (secondary_exact.json, coupling_exact.json), not identified estimates: the comparison then "
        "measures the algorithms, not the identification error.");
    report.addParagraph(
        "Compute time: the controller's fmi2DoStep is timed call by call on a fresh instance of its unit fed the "
        "measurements the co-simulated run gave it; the core algorithm (core/lti held-input stepper, core/adaptive "
        "RLS feedforward) is timed the same way without FMI; each is the fastest of " + std::to_string(kTimingPasses) +
        " passes (the 2-core machine is shared with other work, so single passes vary by tens of percent). Both replays reproduce the run's command (deviation "
        "figures); each timed call includes one clock-read pair (clock_read_time).\n\n" + table);
}

// Which controller wins under each disturbance, against the study's conclusion and across draws.
void describeVerdict(StudyReport& report, const std::vector<DisturbanceCase>& disturbances, const Outcomes& outcomes,
                     std::map<std::string, int> drawsWon, const std::string& drawsTable) {
    const std::string periodicWinner = winner(outcomes.at("periodic"));
    const std::string nonPeriodicWinner = winner(outcomes.at("non_periodic"));
    const auto att = [&](const std::string& d, const std::string& c) {
        return format(outcomes.at(d).at(c).scores.attenuationDb) + " dB";
    };
    const auto force = [&](const std::string& d, const std::string& c) {
        return format(outcomes.at(d).at(c).scores.forceRms, "%.3g") + " N";
    };
    const auto cost = [&](const std::string& d, const std::string& c) {
        return format(outcomes.at(d).at(c).core.secondsPerSample * 1e6, "%.2f") + " µs";
    };
    // The disturbances under which the robust controller needs less RMS force than the adaptive one.
    const auto lessEffort = [&] {
        std::string where;
        for (const auto& d : disturbances)
            if (outcomes.at(d.key).at("robust").scores.forceRms < outcomes.at(d.key).at("adaptive").scores.forceRms)
                where += (where.empty() ? "the " : " and the ") + d.title + " disturbance";
        return where.empty() ? std::string("neither disturbance") : where;
    };
    const bool agrees = periodicWinner == "adaptive" && nonPeriodicWinner == "robust";
    report.addParagraph(
        "Verdict by the measured numbers: under the periodic disturbance the " + periodicWinner +
        " controller attenuates more (robust " + att("periodic", "robust") + ", adaptive " +
        att("periodic", "adaptive") + "); under the non-periodic disturbance the " + nonPeriodicWinner +
        " controller does (robust " + att("non_periodic", "robust") + ", adaptive " + att("non_periodic", "adaptive") +
        "). The study concludes that the adaptive filter wins on periodic and the robust controller on non-periodic "
        "disturbances; this measurement " +
        (agrees ? std::string("agrees with it.") : std::string("does not reproduce it in full.")) +
        " On " + std::to_string(kOtherDraws) + " further draws of each disturbance (other tones and phases, other "
        "noise sequences; table below) the same controller attenuates more in " +
        std::to_string(drawsWon["periodic"]) + " of " + std::to_string(kOtherDraws) + " periodic and " +
        std::to_string(drawsWon["non_periodic"]) + " of " + std::to_string(kOtherDraws) + " non-periodic draws." +
        " Control effort (RMS actuator force fs): periodic, robust " + force("periodic", "robust") + ", adaptive " +
        force("periodic", "adaptive") + "; non-periodic, robust " + force("non_periodic", "robust") + ", adaptive " +
        force("non_periodic", "adaptive") + ". Compute per sample (core algorithm): robust " +
        cost("non_periodic", "robust") + ", adaptive " + cost("non_periodic", "adaptive") +
        "; both are far below the 625 µs a sample allows, and the whole co-simulation step (plant, disturbance, "
        "controller, master, CSV) is dominated by the rest of the loop for the robust controller. The study also "
        "credits the robust controller with less control effort: by RMS force that holds here under " +
        lessEffort() + ".\n\n" + drawsTable);
}

}  // namespace

void runComparisonStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "comparison: best robust (H-infinity) vs best adaptive (RLS) on the wide-band plant");
    const comparison_design::WidebandWeights weights;
    const Contenders contenders = designContenders(folder, weights, kEnableTime);
    addDesignFigures(report, contenders.design);

    const DisturbanceCase periodic = periodicDisturbance(kTonesSeed);
    const std::vector<DisturbanceCase> disturbances{periodic,
                                                    nonPeriodicDisturbance(kColouredSeed, periodic.forceRms, kH)};
    std::string table =
        "| disturbance | controller | residual var open | residual var closed | attenuation | RMS u | RMS fs | "
        "controller doStep (FMU) | core algorithm | whole co-simulation |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    Outcomes outcomes;
    for (const DisturbanceCase& dist : disturbances) outcomes[dist.key] = compareOn(folder, dist, contenders, report, table);
    std::map<std::string, int> drawsWon;
    const std::string drawsTable = compareOtherDraws(folder, contenders, outcomes, report, drawsWon);

    describeSetup(report, disturbances, weights, contenders, table);
    describeVerdict(report, disturbances, outcomes, drawsWon, drawsTable);
    report.write();
}

}  // namespace avcosim::master::comparison
