#include "master/studies/robust/robust_study.hpp"

#include "master/studies/robust/bode_comparison.hpp"
#include "master/studies/robust/controller_robustness.hpp"
#include "master/studies/robust/robust_cosimulation.hpp"
#include "master/studies/robust/robust_metrics.hpp"
#include "master/studies/robust/robust_report.hpp"

#include "core/lti/state_space_json.hpp"
#include "core/plant/structure_loader.hpp"
#include "core/robust/frequency_response.hpp"
#include "core/robust/stability.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/design_record.hpp"
#include "core/robust_problem/disturbance_loop.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/study_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

namespace avcosim::master {

namespace {

// The study's actuator 1/(s/50 + 1): where the loop the design model leaves out has most gain.
constexpr double kActuatorCorner = 50.0;

std::string fixed(double v, const char* format = "%.4g") {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

void writeDkLog(const robust::DkResult& dk, const std::filesystem::path& csv) {
    std::ofstream out(csv);
    out.precision(8);
    out << "iteration,mu_complex,mu_frequency,mu_mixed,gamma,order,scaling_fit_error,stable,seconds\n";
    for (const auto& step : dk.log)
        out << step.iteration << ',' << step.muPeak << ',' << step.muPeakFrequency << ',' << step.mixedMuPeak << ','
            << step.gamma << ',' << step.controllerOrder << ',' << step.scalingFitError << ','
            << step.closedLoopStable << ',' << step.seconds << '\n';
}

void writeReductionCurve(const robust_problem::ReductionCurve& curve, const std::filesystem::path& csv) {
    std::ofstream out(csv);
    out.precision(8);
    out << "order,mu_mixed_upper,stable,mu_mixed_full_scalings\n";
    for (const auto& p : curve.points)
        out << p.order << ',' << p.muUpper << ',' << p.stable << ',' << p.muUpperFullScalings << '\n';
}

// Annex A's design problem: the structure, the nominal generalized plant and the uncertain ones
// with k and b tied and with the eight springs and dampers independent, on Annex A's model and
// with the accelerations' force terms; and the analysis grid.
struct RobustProblem {
    plant::Structure structure;
    lti::StateSpace P;
    robust::UncertainSystem tied, independent, tiedWithForceTerms, independentWithForceTerms;
    std::vector<double> grid;
};

// Writes generalized_plant.json and uncertain_generalized_plant.json into folder.
RobustProblem setUpProblem(const std::filesystem::path& folder) {
    using robust_problem::AccelerationModel;
    const plant::Structure structure = plant::loadStructure(plantStructureFile("robust_study"));
    const auto uncertainPlant = [&](bool tiedParameters, AccelerationModel model) {
        return robust_problem::uncertainGeneralizedPlant(
            structure, tiedParameters ? robust_problem::studyParameters() : robust_problem::independentSpringParameters(structure),
            robust_problem::SensorNoise::Independent, model);
    };
    RobustProblem problem{structure,
                          robust_problem::generalizedPlant(structure),
                          uncertainPlant(true, AccelerationModel::Study),
                          uncertainPlant(false, AccelerationModel::Study),
                          uncertainPlant(true, AccelerationModel::WithForceTerms),
                          uncertainPlant(false, AccelerationModel::WithForceTerms),
                          {}};
    lti::writeStateSpaceJson(problem.P, folder / "generalized_plant.json");
    lti::writeStateSpaceJson(problem.tied.lft(), folder / "uncertain_generalized_plant.json");
    problem.grid = robust_problem::analysisGrid(problem.P);
    return problem;
}

// The designs the build made (and the units pack), with the record of how, copied into folder
// with every DK log and reduction curve: designing them again here would take minutes and could
// only repeat them.
robust_problem::RobustDesigns copyDesignRecord(const std::filesystem::path& designFolder,
                                               const std::filesystem::path& folder) {
    robust_problem::RobustDesigns designs = robust_problem::readDesignRecord(designFolder);
    for (const char* record : {"designs.json", "design_run.json"})
        std::filesystem::copy_file(designFolder / record, folder / record);
    for (const auto& run : designs.dkRuns) writeDkLog(run.result, folder / run.logFile);
    for (const auto& reduction : designs.reductions) writeReductionCurve(reduction.curve, folder / reduction.curveFile);
    return designs;
}

// What the study collects beside its figures, controller by controller.
struct RobustFindings {
    nlohmann::ordered_json metrics;  // metrics.json sections by key
    std::vector<std::string> realisationNotes, divergenceNotes;
    std::set<std::string> divergedRuns;  // CSV files of runs that diverged: left out of the time plots
    std::string table, peakTable;
};

// "bound at frequency" of a grid figure or a peak (infinity: the high-frequency limit).
std::string boundAt(double bound, double frequency) {
    return fixed(bound, "%.4f") + " at " + (std::isinf(frequency) ? std::string("inf") : fixed(frequency, "%.4g"));
}

std::string peakRow(const robust_problem::StudyController& c, const ControllerRobustness& r) {
    const auto both = [](const robust::MuAnalysis& grid, const robust::MuPeak& peak) {
        return boundAt(grid.peakUpper, grid.peakUpperFrequency) + " / " + boundAt(peak.upper, peak.upperFrequency) +
               " | " + boundAt(grid.peakLower, grid.peakLowerFrequency) + " / " + boundAt(peak.lower, peak.lowerFrequency);
    };
    return "| " + c.title + " | " + both(r.performanceMixed, r.performanceMixedPeak) + " | " +
           both(r.performanceComplex, r.performanceComplexPeak) + " | " + both(r.stabilityMixed, r.stabilityMixedPeak) +
           " |\n";
}

// The controller analysed on its design model and co-simulated on the nominal and the
// worst-case plant; writes <key>.json, mu_<key>.csv and the runs' files.
ControllerFindings analyseAndRun(const robust_problem::StudyController& c, const RobustProblem& problem,
                                 const std::filesystem::path& folder) {
    lti::writeStateSpaceJson(c.controller, folder / (c.key + ".json"));
    const bool forceTerms = c.model == robust_problem::AccelerationModel::WithForceTerms;
    ControllerFindings f;
    f.robustness = analyseController(forceTerms ? problem.tiedWithForceTerms : problem.tied,
                                     forceTerms ? problem.independentWithForceTerms : problem.independent, c.controller,
                                     problem.grid);
    writeMuCsv(f.robustness, folder / ("mu_" + c.key + ".csv"));
    f.worst = realiseWorstCase(f.robustness.worstCase, problem.structure.springs.size());
    f.physicalAbscissa = robust::spectralAbscissa(robust_problem::physicalDisturbanceLoop(problem.structure, c.controller).A);
    // H-infinity runs as its own unit with its packed design; the others as LtiController
    // reading the design this study just wrote.
    const bool ownUnit = c.key == "hinf";
    const RobustLoopRun run{ownUnit ? c.unitName : "LtiController",
                            ownUnit ? std::nullopt : std::optional(folder / (c.key + ".json")), true, {}, kRobustStopTime};
    f.unit = run.controllerUnit;
    f.nominal = cosimulate(run, folder, c.key + "_nominal.csv");
    RobustLoopRun worstRun = run;
    worstRun.plant = f.worst.plant;
    f.worstCase = cosimulate(worstRun, folder, c.key + "_worst.csv");
    return f;
}

void noteDivergences(const robust_problem::StudyController& c, const ControllerFindings& f, RobustFindings& findings) {
    if (!f.nominal.divergence.empty()) {
        findings.divergedRuns.insert(c.key + "_nominal.csv");
        findings.divergenceNotes.push_back(
            "- " + c.title + ", nominal plant: " + f.nominal.divergence +
            ". The linear loop of this controller and the plant unit's model has a pole at real part " +
            fixed(f.physicalAbscissa) + " 1/s (with the design model it is stable): the controller's gain from am3 "
            "to u is " + fixed(std::abs(robust::FrequencyResponse(c.controller).at(kActuatorCorner)(0, 1))) +
            " at the actuator's corner (" + fixed(kActuatorCorner) + " rad/s), and the plant unit's am3 carries "
            "the actuator force, which the design model leaves out, so u -> fs -> am3 -> u closes a loop of that "
            "gain through the actuator lag.");
    }
    if (!f.worstCase.divergence.empty()) {
        findings.divergedRuns.insert(c.key + "_worst.csv");
        findings.divergenceNotes.push_back("- " + c.title + ", worst-case plant: " + f.worstCase.divergence +
                                           (f.nominal.divergence.empty() ? "." : "; the nominal loop is already unstable."));
    }
}

// The RMS figures of the runs that did not diverge.
void addRmsFigures(StudyReport& report, const robust_problem::StudyController& c, const ControllerFindings& f) {
    for (const auto& [what, value, run] : {std::tuple{"x2_nominal", f.nominal.x2, &f.nominal},
                                           std::tuple{"fs_nominal", f.nominal.fs, &f.nominal},
                                           std::tuple{"x2_worst", f.worstCase.x2, &f.worstCase},
                                           std::tuple{"fs_worst", f.worstCase.fs, &f.worstCase}}) {
        if (!run->divergence.empty()) continue;
        const std::string name(what);
        const bool nominal = name.ends_with("nominal");
        report.addFigure({"rms_" + name + "_" + c.key, value, name.starts_with("x2") ? "m" : "N",
                          "RMS of " + name.substr(0, 2) + ", " + c.title + ", " +
                              (nominal ? "nominal plant" : "worst-case plant"),
                          {c.key + (nominal ? "_nominal.csv" : "_worst.csv")}, kRobustWindowStart, kRobustStopTime});
    }
}

std::string rmsText(double rms, const LoopRms& run) { return run.divergence.empty() ? fixed(rms) : "diverged"; }

std::string tableRow(const robust_problem::StudyController& c, const ControllerFindings& f,
                     const robust_problem::RobustDesigns& designs) {
    const ControllerRobustness& r = f.robustness;
    return "| " + c.title + " | " + (c.key == "hinf" ? fixed(designs.hinf.synthesis.gamma) : "–") + " | " +
           std::to_string(c.controller.states()) + " | " + fixed(r.performanceMixed.peakUpper) + " / " +
           fixed(r.performanceMixedFull.upper) + " / " + fixed(r.performanceMixed.peakLower) + " | " +
           fixed(r.performanceComplex.peakUpper) + " / " + fixed(r.performanceComplexFull.upper) + " | " +
           fixed(r.stabilityMixed.peakUpper) + " / " + fixed(r.stabilityMixedFull.upper) + " | " +
           fixed(r.stabilityIndependentSprings.peakUpper) + " | " + std::to_string(r.sampledTied.stable) + " / " +
           std::to_string(r.sampledIndependent.stable) + " of " + std::to_string(kSampledPlants) + " | " +
           (r.worstCase.destabilizing ? std::string("unbounded") : fixed(r.worstCase.predictedGain)) + " | " +
           rmsText(f.nominal.x2, f.nominal) + " / " + rmsText(f.worstCase.x2, f.worstCase) + " | " +
           rmsText(f.nominal.fs, f.nominal) + " / " + rmsText(f.worstCase.fs, f.worstCase) + " | " +
           fixed(c.seconds, "%.3g") + " |\n";
}

void studyController(const robust_problem::StudyController& c, const RobustProblem& problem,
                     const robust_problem::RobustDesigns& designs, const std::filesystem::path& folder,
                     StudyReport& report, RobustFindings& findings) {
    const ControllerFindings f = analyseAndRun(c, problem, folder);
    const robust::WorstCase& worst = f.robustness.worstCase;
    findings.realisationNotes.push_back("- " + c.title + ": worst case at " + fixed(worst.frequency) +
                                        " rad/s (predicted gain " + fixed(worst.predictedGain) +
                                        ", realised LFT gain " + fixed(worst.realizedGain) +
                                        "); as plant parameters: " + f.worst.note);
    addControllerMetrics(findings.metrics[c.key], c, designs, f);
    noteDivergences(c, f, findings);
    addRmsFigures(report, c, f);
    findings.table += tableRow(c, f, designs);
    findings.peakTable += peakRow(c, f.robustness);
}

// The loop with the controller off, nominal plant: the reference of every RMS figure.
void runOpenLoop(const std::filesystem::path& folder, StudyReport& report, nlohmann::ordered_json& metrics) {
    const LoopRms open = cosimulate({"LtiController", folder / "hinf.json", false, {}, kRobustStopTime}, folder, "open_loop.csv");
    metrics["open_loop"] = {{"x2", open.x2}, {"fs", open.fs}, {"csv", "open_loop.csv"},
                            {"window", {kRobustWindowStart, kRobustStopTime}}};
    report.addFigure({"rms_x2_open", open.x2, "m", "RMS of x2, open loop, nominal plant", {"open_loop.csv"},
                      kRobustWindowStart, kRobustStopTime});
}

}  // namespace

void runRobustStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "robust: H-infinity, mu-synthesis and order reduction on the three-cart structure (ch. 4)");
    const RobustProblem problem = setUpProblem(folder);
    const std::filesystem::path designFolder = robustDesignDirectory();
    const robust_problem::RobustDesigns designs = copyDesignRecord(designFolder, folder);

    RobustFindings findings{designMetrics(designs, problem.structure, problem.grid), {}, {}, {},
                            "| design | gamma | order | mu RP mixed (upper / full-D-G upper / lower) | mu RP complex "
                            "(independent / repeated scalars, full D) | RS mixed (upper / full-D-G upper) | RS 8 springs | "
                            "sampled stable (tied / 8 springs) | worst-case gain | RMS x2 nom / worst [m] | RMS fs nom / "
                            "worst [N] | design time [s] |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
                            "The same bounds over frequency: the largest on the analysis grid (" +
                                std::to_string(problem.grid.size()) +
                                " points) beside the peak found between its points (golden-section search around the "
                                "three largest grid maxima to a relative 1e-4 in frequency, and the limits at 0 and "
                                "infinity; the lower bound searched at the upper bound's peak and at its own). Each is "
                                "a bound evaluated at the frequency given (rad/s); metrics.json holds both "
                                "(peak_upper, peak_lower).\n\n| design | RP mixed, AB13MD upper: grid / peak | RP mixed "
                                "lower: grid / peak | RP complex upper: grid / peak | RP complex lower: grid / peak | RS "
                                "mixed upper: grid / peak | RS mixed lower: grid / peak |\n|---|---:|---:|---:|---:|---:|---:|\n"};
    for (const auto& c : designs.controllers) studyController(c, problem, designs, folder, report, findings);
    runOpenLoop(folder, report, findings.metrics);
    for (const auto& reduction : designs.reductions)
        findings.metrics[reduction.key]["mu_upper"] = findings.metrics[reduction.key]["robust_performance_mixed"]["upper"];

    describeProblem(report, problem.P, problem.tied, problem.grid, designFolder);
    compareWithStudy(report, findings.metrics, designs);
    describeCosimulation(report, findings.realisationNotes);
    report.addParagraph(findings.table);
    report.addParagraph(findings.peakTable);
    if (!findings.divergenceNotes.empty()) {
        std::string notes = "Runs that diverged (a run that overflowed stopped there, and its CSV holds the rows up to "
                            "that step; the time plots leave every diverged run out):\n";
        for (const auto& n : findings.divergenceNotes) notes += n + "\n";
        report.addParagraph(notes);
    }
    addRobustPlots(report, problem.structure, designs, folder, findings.divergedRuns);
    // metrics.json: the report's traced figures, then the design and analysis figures by controller.
    for (const auto& [key, value] : findings.metrics.items()) report.setSection(key, value);
    report.write();
}

}  // namespace avcosim::master
