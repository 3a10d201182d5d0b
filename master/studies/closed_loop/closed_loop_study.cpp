#include "master/studies/closed_loop/closed_loop_study.hpp"

#include "master/importer/fmu.hpp"
#include "master/studies/closed_loop/closed_loop_comparison.hpp"
#include "master/studies/closed_loop/closed_loop_setup.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/series_window.hpp"
#include "master/studies/common/study_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace avcosim::master {

namespace {

constexpr double kStopTime = 100.0;
constexpr double kStep = 0.01;
constexpr std::array kStepSweep{0.02, 0.01, 0.005};
// RMS from 10 s on: the disturbance's colouring filter (time constant 4 s) starts at rest.
constexpr double kWindowStart = 10.0;

std::string stepLabel(double h) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", h);
    return text;
}

// Runs the loop of one ordering, open at kStep and closed at each step of the sweep, scores each
// closed run against the monolithic solution and adds the figures; the stepping notes of the
// open run go to notes.
void scoreOrdering(Algorithm algorithm, const ClosedLoopDesign& design, const std::filesystem::path& folder,
                   StudyReport& report, std::vector<std::string>& notes) {
    const auto figure = [&](std::string name, double value, std::string unit, std::string what,
                            std::vector<std::string> sources) {
        report.addFigure({std::move(name), value, std::move(unit), std::move(what), std::move(sources),
                          kWindowStart, kStopTime});
    };
    const auto request = [&](const std::string& csv, double h) -> RunRequest {
        return {{std::nullopt, kStopTime, h}, algorithm, {}, folder / csv};
    };
    const std::string alg = algorithmName(algorithm);
    const std::string key = alg == "jacobi" ? "jacobi" : "gauss_seidel";
    const std::string openCsv = "open_loop_" + alg + ".csv";
    const SystemDescription open = closedLoopSystem(design, {false, kStopTime});
    const RecordedRun openRun = runRecorded(open, request(openCsv, kStep));
    for (const auto& note : openRun.summary.notes) notes.push_back(alg + ": " + note);
    const double openRms = windowedRms(openRun.series.time(), openRun.series.column(kX2Column), kWindowStart, kStopTime);
    figure("rms_x2_open_" + key, openRms, "m", "RMS of x2, open loop, " + alg, {openCsv});

    const SystemDescription closed = closedLoopSystem(design, {true, kStopTime});
    for (const double h : kStepSweep) {
        const std::string csv = "closed_loop_" + alg + "_h" + stepLabel(h) + ".csv";
        const RecordedRun run = runRecorded(closed, request(csv, h));
        const ClosedLoopComparison c = compareWithMonolithic(
            design, run.series, h, kWindowStart, kStopTime, folder / ("monolithic_" + alg + "_h" + stepLabel(h) + ".csv"));
        const std::string suffix = key + "_h" + stepLabel(h);
        if (h == kStep) {
            figure("rms_x2_closed_" + key, c.cosimRms, "m", "RMS of x2, closed loop, " + alg, {csv});
            figure("rms_x2_monolithic_" + key, c.monolithicRms, "m",
                   "RMS of x2, monolithic closed loop driven by the d column of " + csv, {csv});
            figure("attenuation_x2_" + key, 20.0 * std::log10(openRms / c.cosimRms), "dB",
                   "20 log10(open RMS / closed RMS) of x2, " + alg, {openCsv, csv});
        }
        figure("rms_gap_" + suffix, c.rmsGapPercent, "%",
               "abs(RMS co-sim - RMS monolithic) / RMS monolithic, " + alg + ", h = " + stepLabel(h) + " s", {csv});
        figure("trajectory_error_" + suffix, c.trajectoryErrorPercent, "%",
               "RMS(x2 co-sim - x2 monolithic) / RMS monolithic, " + alg + ", h = " + stepLabel(h) + " s", {csv});
    }
}

void describe(StudyReport& report, const std::vector<std::string>& orderNotes) {
    report.addParagraph(
        "Disturbance: unit white noise through Wdist = 0.25/(s+0.25) (DisturbanceSource), on cart 1 of the "
        "robust-study ThreeCartPlant (m = 1, k = 2, b = 0.01, actuator 1/(s/50+1)). Controller: continuous LQG "
        "designed in core/lti on plantModel(robust_study.urdf, read from the packed ThreeCartPlant's resources), measuring a2 and a3 (the plant's am2, am3), state "
        "weight on x2 only; the LtiController unit discretises it exactly over the communication step "
        "(controller.json). Open loop: the same system with the controller's enable time after the stop time.");
    report.addParagraph(
        "Jacobi: every unit reads the outputs of the previous communication point, so an output at point n "
        "reflects inputs up to point n-1. Gauss-Seidel: units step in connection order, disturbance -> plant -> "
        "controller; the plant <-> controller cycle is broken before the plant (first in element order), whose "
        "command u is the controller's output of the previous point. Monolithic: plant and controller joined with "
        "core/lti and discretised exactly at h, driven by the d column recorded in each co-simulation CSV (held "
        "over each step, as the plant receives it); the figures `rms_gap_*` and `trajectory_error_*` say how far "
        "each co-simulation is from it, for h = 0.02, 0.01 and 0.005 s. RMS over t in [10, 100] s. The "
        "disturbance unit draws one white-noise sample per step, so d itself changes with h: compare RMS values "
        "only at equal h, and the gaps across h.");
    std::string notes = "Stepping notes:";
    for (const auto& n : orderNotes) notes += "\n- " + n;
    if (!orderNotes.empty()) report.addParagraph(notes);
}

void addPlots(StudyReport& report) {
    const std::string main = "closed_loop_jacobi_h" + stepLabel(kStep) + ".csv";
    report.addPlot({"x2_open_vs_closed.png",
                    "x2: open loop vs LQG closed loop (h = 0.01 s)",
                    "x2 [m]",
                    {{"open_loop_jacobi.csv", kX2Column, "open loop (Jacobi)"},
                     {main, kX2Column, "closed loop (Jacobi)"},
                     {"closed_loop_gauss-seidel_h0.01.csv", kX2Column, "closed loop (Gauss-Seidel)"}},
                    0.0,
                    kStopTime});
    report.addPlot({"x2_cosim_vs_monolithic.png",
                    "x2 closed loop: co-simulation vs monolithic, 40-60 s (h = 0.01 s)",
                    "x2 [m]",
                    {{main, kX2Column, "Jacobi"},
                     {"closed_loop_gauss-seidel_h0.01.csv", kX2Column, "Gauss-Seidel"},
                     {"monolithic_jacobi_h0.01.csv", "x2", "monolithic"}},
                    40.0,
                    60.0});
    report.addPlot({"actuator_force.png",
                    "actuator force fs, closed loop (Jacobi, h = 0.01 s)",
                    "fs [N]",
                    {{main, kForceColumn, "fs"}},
                    0.0,
                    kStopTime});
}

}  // namespace

ClosedLoopDesign designClosedLoopOnPackedPlant(const std::filesystem::path& folder) {
    // The unpacked copy lives as long as `plant`: long enough for the design to read it.
    const auto plant = importer::Fmu::load(packedFmu("ThreeCartPlant"));
    const auto structure = plant->resourceDirectory() / "robust_study.urdf";
    if (!std::filesystem::exists(structure))
        throw std::runtime_error(plant->file().string() + " has no resources/robust_study.urdf");
    return designClosedLoop(structure, folder);
}

void runClosedLoopStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "closed_loop: LQG on the robust-study plant, co-simulation vs monolithic");
    const ClosedLoopDesign design = designClosedLoopOnPackedPlant(folder);
    // The systems as files, so that `avcosim run` repeats any run of the study.
    writeClosedLoopSystem(design, {true, kStopTime}, folder / "closed_loop.ssd");
    writeClosedLoopSystem(design, {false, kStopTime}, folder / "open_loop.ssd");
    std::vector<std::string> notes;
    for (const Algorithm algorithm : {Algorithm::Jacobi, Algorithm::GaussSeidel})
        scoreOrdering(algorithm, design, folder, report, notes);
    describe(report, notes);
    addPlots(report);
    report.write();
}

}  // namespace avcosim::master
