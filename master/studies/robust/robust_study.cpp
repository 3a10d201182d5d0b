#include "robust_study.hpp"

#include "bode_comparison.hpp"
#include "controller_robustness.hpp"
#include "robust_problem/design_record.hpp"
#include "robust_loop_system.hpp"

#include "robust/frequency_response.hpp"
#include "robust/stability.hpp"
#include "lti/state_space_json.hpp"
#include "robust_problem/disturbance_loop.hpp"
#include "model/structure_loader.hpp"
#include "recorder/csv_table.hpp"
#include "robust_problem/analysis_grid.hpp"
#include "robust_problem/generalized_plant.hpp"
#include "robust_problem/uncertain_plant.hpp"
#include "stepping/run_requests.hpp"
#include "studies/closed_loop_comparison.hpp"
#include "studies/fmu_locator.hpp"
#include "studies/study_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>

namespace avcosim::master {

namespace {

constexpr double kStopTime = 100.0;
constexpr double kStep = 0.01;
// RMS from 10 s on: the colouring filter (time constant 4 s) starts at rest.
constexpr double kWindowStart = 10.0;
// A run counts as diverged when x2's RMS over the second half of the window is this many times
// that over the first half.
constexpr double kGrowthFactor = 10.0;
// The study's actuator 1/(s/50 + 1): where the loop the design model leaves out has most gain.
constexpr double kActuatorCorner = 50.0;

std::string fixed(double v, const char* format = "%.4g") {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

struct RmsPair {
    double x2 = 0.0, fs = 0.0;
    // Why the run diverged, empty when it did not: it stopped early (a unit's output overflowed;
    // the RMS figures are then NaN and the CSV holds the rows up to there), or x2 grows by
    // kGrowthFactor within the window.
    std::string divergence;
};

RmsPair cosimulate(const RobustLoopRun& run, const std::filesystem::path& folder, const std::string& csv) {
    writeRobustLoopSystem(run, folder / (csv.substr(0, csv.size() - 4) + ".ssd"));
    try {
        runSystemFile(folder / (csv.substr(0, csv.size() - 4) + ".ssd"),
                      {{std::nullopt, kStopTime, kStep}, Algorithm::Jacobi, {}, folder / csv});
    } catch (const std::runtime_error& e) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, e.what()};
    }
    const CsvTable table = CsvTable::read(folder / csv);
    RmsPair rms{windowedRms(table, kRobustX2, kWindowStart, kStopTime), windowedRms(table, kRobustForce, kWindowStart, kStopTime), {}};
    // A loop driven by stationary noise has about the same RMS in both halves of the window; an
    // unstable one that has not overflowed yet grows by orders of magnitude.
    const double middle = 0.5 * (kWindowStart + kStopTime);
    const double early = windowedRms(table, kRobustX2, kWindowStart, middle), late = windowedRms(table, kRobustX2, middle, kStopTime);
    if (!(late <= kGrowthFactor * early))
        rms.divergence = "x2 grows: RMS " + fixed(late) + " m over [" + fixed(middle) + ", " + fixed(kStopTime) +
                         "] s against " + fixed(early) + " m over [" + fixed(kWindowStart) + ", " + fixed(middle) + "] s";
    return rms;
}

std::string rmsText(double rms, const RmsPair& run) { return run.divergence.empty() ? fixed(rms) : "diverged"; }

nlohmann::ordered_json muFigures(const robust::MuAnalysis& mu) {
    return {{"upper", mu.peakUpper}, {"upper_frequency", mu.peakUpperFrequency},
            {"lower", mu.peakLower}, {"lower_frequency", mu.peakLowerFrequency}};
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

}  // namespace

void runRobustStudy(const std::filesystem::path& folder) {
    StudyReport report(folder, "robust: H-infinity, mu-synthesis and order reduction on the three-cart structure (ch. 4)");
    const plant::Structure structure = plant::loadStructure(AVCOSIM_PLANT_RESOURCES "/robust_study.urdf");
    const lti::StateSpace P = robust_problem::generalizedPlant(structure);
    lti::writeStateSpaceJson(P, folder / "generalized_plant.json");
    using robust_problem::AccelerationModel;
    // The uncertain plants with k and b tied and with the eight springs and dampers independent,
    // on Annex A's model and with the accelerations' force terms.
    const auto uncertainPlant = [&](bool tiedParameters, AccelerationModel model) {
        return robust_problem::uncertainGeneralizedPlant(
            structure, tiedParameters ? robust_problem::studyParameters() : robust_problem::independentSpringParameters(structure),
            robust_problem::SensorNoise::Independent, model);
    };
    const robust::UncertainSystem tied = uncertainPlant(true, AccelerationModel::Study);
    const robust::UncertainSystem independent = uncertainPlant(false, AccelerationModel::Study);
    const robust::UncertainSystem tiedWithForceTerms = uncertainPlant(true, AccelerationModel::WithForceTerms);
    const robust::UncertainSystem independentWithForceTerms = uncertainPlant(false, AccelerationModel::WithForceTerms);
    lti::writeStateSpaceJson(tied.lft(), folder / "uncertain_generalized_plant.json");
    const std::vector<double> grid = robust_problem::analysisGrid(P);

    // The designs the build made (and the units pack), with the record of how: designing them
    // again here would take minutes and could only repeat them.
    const std::filesystem::path designFolder = robustDesignDirectory();
    const robust_problem::RobustDesigns designs = robust_problem::readDesignRecord(designFolder);
    std::filesystem::copy_file(designFolder / "designs.json", folder / "designs.json");
    for (const auto& run : designs.dkRuns) writeDkLog(run.result, folder / run.logFile);
    for (const auto& reduction : designs.reductions) writeReductionCurve(reduction.curve, folder / reduction.curveFile);

    nlohmann::ordered_json metrics;
    const auto& h = designs.hinf.synthesis;
    metrics["hinf"] = {{"gamma", h.gamma},
                       {"gamma_infeasible_below", h.gammaLowerBound},
                       {"closed_loop_hinf", h.closedLoopNormAb13dd},
                       {"closed_loop_hinf_sweep", h.closedLoopNormSweep},
                       {"peak_frequency", h.peakFrequency},
                       {"sb10fd_calls", h.iterations}};
    {
        robust::HinfOptions regularised;
        regularised.regularization = 1e-3;
        const auto shared = robust_problem::designHinf(
            robust_problem::generalizedPlant(structure, {robust_problem::SensorNoise::Shared, false}), regularised);
        metrics["hinf_shared_noise"] = {{"gamma", shared.synthesis.gamma},
                                        {"regularization", shared.synthesis.regularization},
                                        {"order", shared.controller.states()}};
    }
    for (const auto& run : designs.dkRuns) {
        auto& m = metrics[run.key];
        if (!run.failure.empty()) m["dk_failure"] = run.failure;
        m["dk_seconds"] = run.seconds;
        m["dk_iterations"] = run.result.log.size();
        m["dk_stop_reason"] = run.result.stopReason;
        m["dk_log"] = run.logFile;
    }
    for (const auto& reduction : designs.reductions) {
        auto& m = metrics[reduction.key];
        m["of"] = reduction.of;
        m["choice"] = reduction.choice;
        m["curve"] = reduction.curveFile;
        m["curve_orders"] = reduction.sweep == robust_problem::ReductionSweep::EveryOrder
                                ? "every order"
                                : "from the lowest order up to the first with mu < 1";
        if (reduction.curve.smallestRobustOrder) m["smallest_order_mu_below_1"] = *reduction.curve.smallestRobustOrder;
        if (reduction.curve.smallestRobustOrderFullScalings)
            m["smallest_order_mu_below_1_full_scalings"] = *reduction.curve.smallestRobustOrderFullScalings;
    }
    metrics["frequency_grid"] = {{"points", grid.size()}, {"from", grid.front()}, {"to", grid.back()}};

    const std::size_t springs = structure.springs.size();
    std::vector<std::string> realisationNotes, divergenceNotes;
    std::set<std::string> divergedRuns;  // CSV files of runs that diverged: left out of the time plots
    std::string table =
        "| design | gamma | order | mu RP mixed (upper / full-D-G upper / lower) | mu RP complex (independent / repeated scalars, full D) | "
        "RS mixed (upper / full-D-G upper) | RS 8 springs | "
        "sampled stable (tied / 8 springs) | worst-case gain | RMS x2 nom / worst [m] | RMS fs nom / worst [N] | design time [s] |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& c : designs.controllers) {
        lti::writeStateSpaceJson(c.controller, folder / (c.key + ".json"));
        const bool forceTerms = c.model == AccelerationModel::WithForceTerms;
        const ControllerRobustness r = analyseController(forceTerms ? tiedWithForceTerms : tied,
                                                         forceTerms ? independentWithForceTerms : independent, c.controller, grid);
        writeMuCsv(r, folder / ("mu_" + c.key + ".csv"));
        const WorstCaseRealisation worst = realiseWorstCase(r.worstCase, springs);
        const double physicalAbscissa =
            robust::spectralAbscissa(robust_problem::physicalDisturbanceLoop(structure, c.controller).A);
        realisationNotes.push_back("- " + c.title + ": worst case at " + fixed(r.worstCase.frequency) +
                                   " rad/s (predicted gain " + fixed(r.worstCase.predictedGain) + ", realised LFT gain " +
                                   fixed(r.worstCase.realizedGain) + "); as plant parameters: " + worst.note);

        // H-infinity runs as its own unit with its packed design; the others as LtiController
        // reading the design this study just wrote.
        const bool ownUnit = c.key == "hinf";
        const RobustLoopRun run{ownUnit ? c.unitName : "LtiController",
                                ownUnit ? std::nullopt : std::optional(folder / (c.key + ".json")), true, {}, kStopTime};
        const RmsPair nominal = cosimulate(run, folder, c.key + "_nominal.csv");
        RobustLoopRun worstRun = run;
        worstRun.plant = worst.plant;
        const RmsPair worstRms = cosimulate(worstRun, folder, c.key + "_worst.csv");

        auto& m = metrics[c.key];
        m["order"] = c.controller.states();
        m["design_seconds"] = c.seconds;
        m["controller"] = c.key + ".json";
        m["unit"] = run.controllerUnit;
        m["nominal_closed_loop_hinf"] = r.nominalPeak;
        // The bracket of robust performance in the design's own terms: for Annex A's complex design,
        // complex mu with k and b as repeated scalars (its objective), whose lower bound the mixed
        // one is (a real perturbation lies in the complex set); mixed mu for the others.
        const auto dk = std::find_if(designs.dkRuns.begin(), designs.dkRuns.end(), [&](const auto& d) { return d.key == c.key; });
        const bool repeatedComplex = dk != designs.dkRuns.end() && dk->method == robust::DkMethod::ComplexMuRepeatedScalars;
        m["mu_kind"] = repeatedComplex ? "complex, k and b as repeated scalars" : "mixed";
        m["mu_upper"] = repeatedComplex ? r.performanceComplexFull.upper : r.performanceMixed.peakUpper;
        m["mu_lower"] = r.performanceMixed.peakLower;
        m["robust_performance_mixed"] = muFigures(r.performanceMixed);
        m["robust_performance_complex"] = muFigures(r.performanceComplex);
        m["robust_stability_mixed"] = muFigures(r.stabilityMixed);
        m["robust_stability_complex"] = muFigures(r.stabilityComplex);
        m["robust_stability_independent_springs"] = muFigures(r.stabilityIndependentSprings);
        m["robust_performance_mixed"]["full_scaling_upper"] = r.performanceMixedFull.upper;
        m["robust_performance_mixed"]["full_scaling_upper_frequency"] = r.performanceMixedFull.frequency;
        m["robust_performance_complex"]["full_scaling_upper"] = r.performanceComplexFull.upper;
        m["robust_performance_complex"]["full_scaling_upper_frequency"] = r.performanceComplexFull.frequency;
        m["robust_stability_mixed"]["full_scaling_upper"] = r.stabilityMixedFull.upper;
        m["robust_stability_mixed"]["full_scaling_upper_frequency"] = r.stabilityMixedFull.frequency;
        m["mu_csv"] = "mu_" + c.key + ".csv";
        m["sampled_stable"] = {{"tied_k_b", r.sampledTied.stable}, {"independent_springs", r.sampledIndependent.stable},
                               {"samples", kSampledPlants},
                               {"worst_spectral_abscissa_tied", r.sampledTied.worstSpectralAbscissa},
                               {"worst_spectral_abscissa_independent", r.sampledIndependent.worstSpectralAbscissa}};
        m["worst_case"] = {{"gain_upper_bound", r.worstCase.gainUpperBound},
                           {"predicted_gain", r.worstCase.predictedGain},
                           {"realized_gain", r.worstCase.realizedGain},
                           {"frequency", r.worstCase.frequency},
                           {"destabilizing", r.worstCase.destabilizing},
                           {"plant_k", worst.plant.stiffness.front()},
                           {"plant_b", worst.plant.damping.front()},
                           {"plant_input_delay", worst.plant.inputDelay},
                           {"plant_actuator_gain", worst.plant.actuatorGain},
                           {"plant_actuator_pole", worst.plant.actuatorPole},
                           {"multiplier_band_mismatch", worst.bandMismatch}};
        m["physical_loop_spectral_abscissa"] = physicalAbscissa;
        m["rms"] = {{"x2_nominal", nominal.x2}, {"fs_nominal", nominal.fs}, {"x2_worst", worstRms.x2},
                    {"fs_worst", worstRms.fs}, {"nominal_csv", c.key + "_nominal.csv"},
                    {"worst_csv", c.key + "_worst.csv"}, {"window", {kWindowStart, kStopTime}}};
        if (!nominal.divergence.empty()) {
            m["rms"]["nominal_diverged"] = nominal.divergence;
            divergedRuns.insert(c.key + "_nominal.csv");
        }
        if (!worstRms.divergence.empty()) {
            m["rms"]["worst_diverged"] = worstRms.divergence;
            divergedRuns.insert(c.key + "_worst.csv");
        }
        if (!nominal.divergence.empty())
            divergenceNotes.push_back(
                "- " + c.title + ", nominal plant: " + nominal.divergence +
                ". The linear loop of this controller and the plant unit's model has a pole at real part " +
                fixed(physicalAbscissa) + " 1/s (with the design model it is stable): the controller's gain from am3 "
                "to u is " + fixed(std::abs(robust::FrequencyResponse(c.controller).at(kActuatorCorner)(0, 1))) +
                " at the actuator's corner (" + fixed(kActuatorCorner) + " rad/s), and the plant unit's am3 carries "
                "the actuator force, which the design model leaves out, so u -> fs -> am3 -> u closes a loop of that "
                "gain through the actuator lag.");
        if (!worstRms.divergence.empty())
            divergenceNotes.push_back("- " + c.title + ", worst-case plant: " + worstRms.divergence +
                                      (nominal.divergence.empty() ? "." : "; the nominal loop is already unstable."));
        for (const auto& [what, value, csv, run] : {std::tuple{"x2_nominal", nominal.x2, c.key + "_nominal.csv", &nominal},
                                                    std::tuple{"fs_nominal", nominal.fs, c.key + "_nominal.csv", &nominal},
                                                    std::tuple{"x2_worst", worstRms.x2, c.key + "_worst.csv", &worstRms},
                                                    std::tuple{"fs_worst", worstRms.fs, c.key + "_worst.csv", &worstRms}})
            if (run->divergence.empty()) report.addFigure({"rms_" + std::string(what) + "_" + c.key, value, std::string(what).starts_with("x2") ? "m" : "N",
                              "RMS of " + std::string(what).substr(0, 2) + ", " + c.title + ", " +
                                  (std::string(what).ends_with("nominal") ? "nominal plant" : "worst-case plant"),
                              {csv}, kWindowStart, kStopTime});
        table += "| " + c.title + " | " + (c.key == "hinf" ? fixed(h.gamma) : "–") + " | " +
                 std::to_string(c.controller.states()) + " | " + fixed(r.performanceMixed.peakUpper) + " / " +
                 fixed(r.performanceMixedFull.upper) + " / " + fixed(r.performanceMixed.peakLower) + " | " +
                 fixed(r.performanceComplex.peakUpper) + " / " + fixed(r.performanceComplexFull.upper) + " | " +
                 fixed(r.stabilityMixed.peakUpper) + " / " + fixed(r.stabilityMixedFull.upper) + " | " +
                 fixed(r.stabilityIndependentSprings.peakUpper) + " | " +
                 std::to_string(r.sampledTied.stable) + " / " + std::to_string(r.sampledIndependent.stable) + " of " +
                 std::to_string(kSampledPlants) + " | " +
                 (r.worstCase.destabilizing ? std::string("unbounded") : fixed(r.worstCase.predictedGain)) + " | " +
                 rmsText(nominal.x2, nominal) + " / " + rmsText(worstRms.x2, worstRms) + " | " +
                 rmsText(nominal.fs, nominal) + " / " + rmsText(worstRms.fs, worstRms) +
                 " | " + fixed(c.seconds, "%.3g") + " |\n";
    }
    const RmsPair open = cosimulate({"LtiController", folder / "hinf.json", false, {}, kStopTime}, folder, "open_loop.csv");
    metrics["open_loop"] = {{"x2", open.x2}, {"fs", open.fs}, {"csv", "open_loop.csv"}, {"window", {kWindowStart, kStopTime}}};
    report.addFigure({"rms_x2_open", open.x2, "m", "RMS of x2, open loop, nominal plant", {"open_loop.csv"}, kWindowStart, kStopTime});
    for (const auto& reduction : designs.reductions)
        metrics[reduction.key]["mu_upper"] = metrics[reduction.key]["robust_performance_mixed"]["upper"];

    report.addParagraph(
        "Design problem (core/robust_problem, Annex A): carts m = 1, k = 2 in [1.5, 2.5], b = 0.01 in [0.008, 0.012] "
        "for all four springs and dampers; actuator 1/(s/50+1) with Wunc = makeweight(0.4, 2, 1.5) = (1.5 s + " +
        fixed(0.4 * 2.4398) + ")/(s + 2.4398), |unc| <= 0.35; force error Wunmod = 2.1 s/(s+40), |deltaT| <= 0.4; weights "
        "Wu, WP, Wacc3, Wdist as Annex A; sensor noise 0.001 (am2) and 0.05 (am3) as two independent inputs. The design "
        "model's accelerations leave out the direct force terms, as Annex A does; the plant unit keeps them. Nominal "
        "generalized plant: " + std::to_string(P.states()) + " states (generalized_plant.json); with the uncertainty "
        "channels " + std::to_string(tied.lft().states()) + " states (uncertain_generalized_plant.json), k and b each "
        "pulled out with multiplicity 3. Frequency grid: " + std::to_string(grid.size()) + " points, 0.01-1000 rad/s "
        "plus the carts' resonances.");
    report.addParagraph(
        "The designs are the build's (avcosim-robust-design, run once to give each controller unit its resource): "
        "this study reads them and the record of how they were made (designs.json, copied here from " +
        designFolder.string() + "), so that it analyses and runs exactly the controllers the units pack. Design "
        "times are those of the build's run, which shared the machine with the rest of the build.");
    // A figure of a design that may be missing (no DK controller), as text.
    const auto figure = [&](const char* key, const char* field, const char* sub = nullptr) -> std::string {
        if (!metrics.contains(key) || !metrics[key].contains(field)) return "not designed";
        const auto& v = sub ? metrics[key][field][sub] : metrics[key][field];
        return fixed(v.get<double>());
    };
    const auto text = [&](const char* key, const char* field) -> std::string {
        return metrics.contains(key) && metrics[key].contains(field) ? metrics[key][field].get<std::string>() : "not designed";
    };
    report.addParagraph(
        "Side by side with the study (ch. 4): H-infinity closed-loop peak 0.3461 (here gamma " + fixed(h.gamma) +
        ", AB13DD " + fixed(h.closedLoopNormAb13dd) + " at " + fixed(h.peakFrequency) + " rad/s), 13 states (here " +
        std::to_string(designs.hinf.controller.states()) + ": the study's 13 include the two states of Wunmod and Wunc, "
        "which the nominal plant does not reach); the study's H-infinity 'controller gain of 6.23 at 1.95 rad/s' comes "
        "from its robust performance report (here mu RP mixed " + figure("hinf", "robust_performance_mixed", "upper") + " at " +
        figure("hinf", "robust_performance_mixed", "upper_frequency") + " rad/s); complex mu 1.2538 with 35 "
        "states (here " + figure("mu_complex", "robust_performance_complex", "full_scaling_upper") + " with k and b as "
        "repeated complex scalars, the objective of its DK iteration (dk_log.csv: each D-step fits AB13MD's diagonal D, "
        "then a full D on k's and b's blocks chosen to minimise the scaled peak; its lower bound is the mixed one, " +
        figure("mu_complex", "mu_lower") + ", a real perturbation), and " +
        figure("mu_complex", "robust_performance_complex", "upper") + " with them as independent complex scalars, with " +
        figure("mu_complex", "order") + " states; MATLAB's dksyn uses other grids and fits); "
        "mixed mu 0.8271 with 87 states (here " + figure("mu_mixed", "mu_upper") +
        ", " + figure("mu_mixed", "robust_performance_mixed", "full_scaling_upper") + " with full D and G on the repeated k "
        "and b, with " + figure("mu_mixed", "order") + " states, by D-G-K iteration (dk_log_mixed.csv): each K-step scales "
        "the plant by a fitted D, normalises it by the last mixed peak and realises a smooth fitted G on each real "
        "channel by the two-port of its J-spectral factor, so that the H-infinity norm bounds mixed mu; MATLAB's dksyn "
        "uses other grids and fits); reduced order 8 "
        "with 0.9796 (here order " + figure("reduced", "order") + " with " + figure("reduced", "mu_upper") + ", full D-G " +
        figure("reduced", "robust_performance_mixed", "full_scaling_upper") + "; " +
        text("reduced", "choice") + ")." + (designs.find("mu_mixed") ? "" : " D-G-K iteration failed: " +
        text("mu_mixed", "dk_failure") + "; the study reduced the H-infinity controller instead.") + " The study fed both noise weights "
        "from one input; that plant has a rank-1 D21 and needs regularisation (1e-3): gamma " +
        fixed(metrics["hinf_shared_noise"]["gamma"]) + ".");
    report.addParagraph(
        "Two upper bounds of mu: AB13MD takes real blocks of size 1 only, so each of k and b, which enter three times, "
        "is bounded as three independent scalars with diagonal D and G scalings; 'full-D-G' is the bound with a full "
        "Hermitian 3x3 D and G on each (core/robust/full_scaling_bound: bisection on the level, one DSDP semidefinite "
        "program per level, each accepted level rechecked by an eigenvalue decomposition of the LMI), taken where the "
        "AB13MD bound could hold the peak. For the complex problem the same with G = 0 bounds k and b as repeated complex "
        "scalars, a smaller set than the independent complex scalars of AB13MD's complex column. The table's 'upper' columns and the DK iterations use AB13MD's bound, except the complex DK iteration on Annex A's model, which stops on the repeated-scalar bound; the reduced orders are chosen by the full-scaling one.");
    report.addParagraph(
        "Beyond the study: the same problem with the accelerations as the plant unit measures them (the actuator "
        "force on cart 3 reaches am3), each design analysed on that model. Complex mu (DK, dk_log_force_terms.csv): "
        "robust performance mu complex " + figure("mu_force_terms", "robust_performance_complex", "upper") + ", mixed " +
        figure("mu_force_terms", "robust_performance_mixed", "upper") + ", " + figure("mu_force_terms", "order") +
        " states. Mixed mu (dk_log_mixed_force_terms.csv; D-G-K progressed slowly on this model, so this is a DK "
        "iteration on complex D whose K-steps are also weighted by a fit of mixed mu / complex mu over frequency, a "
        "mu-K weighting, not D-G-K): mixed " +
        figure("mu_mixed_force_terms", "mu_upper") + " / " + figure("mu_mixed_force_terms", "mu_lower") + ", " +
        figure("mu_mixed_force_terms", "order") + " states, robust stability mixed " +
        figure("mu_mixed_force_terms", "robust_stability_mixed", "upper") + "; its truncation to order " +
        figure("reduced_force_terms", "order") + " keeps mixed mu " + figure("reduced_force_terms", "mu_upper") + " (" +
        text("reduced_force_terms", "choice") + "; reduction_curve_force_terms.csv holds the orders up to it). "
        "These are the designs that run on the plant unit.");
    report.addParagraph(
        "Co-simulation: DisturbanceSource (unit white noise per step through Wdist = 0.25/(s+0.25), seed 1), "
        "ThreeCartPlant (structure robust_study, exact ZOH map, no sensor noise, as the study's lsim), the controller "
        "unit (H-infinity: HinfController.fmu with its packed design; the others: LtiController.fmu reading the JSON "
        "written here), Jacobi, h = 0.01 s, 100 s; RMS over [10, 100] s. Jacobi adds one step (0.01 s) of delay around "
        "the loop in every run. Worst case: core/robust's worst-case gain of the (k, b, deltaT, unc) closed loop and "
        "its perturbation, realised as plant parameters:\n" + [&] {
            std::string notes;
            for (const auto& n : realisationNotes) notes += n + "\n";
            return notes;
        }());
    report.addParagraph(table);
    if (!divergenceNotes.empty()) {
        std::string notes = "Runs that diverged (a run that overflowed stopped there, and its CSV holds the rows up to that step; the time plots leave every diverged run out):\n";
        for (const auto& n : divergenceNotes) notes += n + "\n";
        report.addParagraph(notes);
    }
    for (const auto& plot : writeBodeComparison(structure, designs.controllers, folder))
        report.addParagraph(plot.find("not drawn") == std::string::npos ? "![" + plot + "](" + plot + ")" : "Plot " + plot);
    TimePlot curvePlot{.png = folder / "reduction_curve.png",
                       .title = "mixed mu (robust performance) vs order of the truncation",
                       .yLabel = "mu",
                       .series = {},
                       .xLabel = "controller order"};
    for (const auto& reduction : designs.reductions)
        for (const auto& [column, bound] : {std::pair{"mu_mixed_upper", "AB13MD"}, {"mu_mixed_full_scalings", "full D-G"}})
            curvePlot.series.push_back({folder / reduction.curveFile, column, reduction.of + ", " + bound});
    const auto curveFailure = drawTimePlot(curvePlot);
    report.addParagraph(curveFailure ? "Plot reduction_curve.png: not drawn: " + *curveFailure : "![reduction_curve.png](reduction_curve.png)");
    for (const auto& c : designs.controllers) {
        const auto png = "mu_" + c.key + ".png";
        TimePlot plot{.png = folder / png, .title = "mu over frequency, " + c.title, .yLabel = "mu", .series = {},
                      .xLabel = "frequency [rad/s]", .logX = true};
        for (const auto& [column, legend] : {std::pair{"rp_mixed_upper", "RP mixed upper"},
                                             {"rp_mixed_lower", "RP mixed lower"},
                                             {"rp_complex_upper", "RP complex upper"},
                                             {"rs_mixed_upper", "RS mixed upper"},
                                             {"rs_springs8_upper", "RS 8 springs upper"}})
            plot.series.push_back({folder / ("mu_" + c.key + ".csv"), column, legend});
        const auto failure = drawTimePlot(plot);
        report.addParagraph(failure ? "Plot " + png + ": not drawn: " + *failure : "![" + png + "](" + png + ")");
    }
    for (const auto& [column, unit, label] : {std::tuple{kRobustX2, "x2 [m]", "x2"}, std::tuple{kRobustForce, "fs [N]", "fs"}})
        for (const char* plantCase : {"nominal", "worst"}) {
            TimePlot plot{std::string(label) + "_" + plantCase + ".png",
                          std::string(label) + ", " + plantCase + " plant", unit, {}, 0.0, kStopTime};
            if (std::string(plantCase) == "nominal") plot.series.push_back({"open_loop.csv", column, "open loop"});
            for (const auto& c : designs.controllers)
                if (!divergedRuns.contains(c.key + "_" + plantCase + ".csv"))
                    plot.series.push_back({c.key + "_" + plantCase + ".csv", column, c.title});
            report.addPlot(plot);
        }
    report.write();

    // metrics.json: the report's traced figures plus the design and analysis figures by controller.
    nlohmann::ordered_json merged;
    std::ifstream(folder / "metrics.json") >> merged;
    for (auto& [key, value] : metrics.items()) merged[key] = value;
    std::ofstream(folder / "metrics.json") << merged.dump(2) << '\n';
}

}  // namespace avcosim::master
