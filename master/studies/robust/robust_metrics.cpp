#include "master/studies/robust/robust_metrics.hpp"

#include "core/robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <cmath>

namespace avcosim::master {

namespace {

nlohmann::ordered_json muFigures(const robust::MuAnalysis& mu) {
    return {{"upper", mu.peakUpper}, {"upper_frequency", mu.peakUpperFrequency},
            {"lower", mu.peakLower}, {"lower_frequency", mu.peakLowerFrequency}};
}

// The bounds' peak over frequency beside the grid's (a frequency of -1 stands for infinity, which
// JSON cannot hold).
void addPeakFigures(nlohmann::ordered_json& m, const robust::MuPeak& peak) {
    const auto frequency = [](double w) { return std::isinf(w) ? -1.0 : w; };
    m["peak_upper"] = peak.upper;
    m["peak_upper_frequency"] = frequency(peak.upperFrequency);
    m["peak_lower"] = peak.lower;
    m["peak_lower_frequency"] = frequency(peak.lowerFrequency);
    m["peak_frequency_tolerance"] = peak.frequencyTolerance;
}

// The bracket of robust performance in the design's own terms: for Annex A's complex design,
// complex mu with k and b as repeated scalars (its objective), whose lower bound the mixed one is
// (a real perturbation lies in the complex set); mixed mu for the others.
void addMuBracket(nlohmann::ordered_json& m, const robust_problem::StudyController& c,
                  const robust_problem::RobustDesigns& designs, const ControllerRobustness& r) {
    const auto dk = std::find_if(designs.dkRuns.begin(), designs.dkRuns.end(), [&](const auto& d) { return d.key == c.key; });
    const bool repeatedComplex = dk != designs.dkRuns.end() && dk->method == robust::DkMethod::ComplexMuRepeatedScalars;
    m["mu_kind"] = repeatedComplex ? "complex, k and b as repeated scalars" : "mixed";
    m["mu_upper"] = repeatedComplex ? r.performanceComplexFull.upper : r.performanceMixed.peakUpper;
    m["mu_lower"] = r.performanceMixed.peakLower;
}

void addMuAnalyses(nlohmann::ordered_json& m, const ControllerRobustness& r) {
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
    addPeakFigures(m["robust_performance_mixed"], r.performanceMixedPeak);
    addPeakFigures(m["robust_performance_complex"], r.performanceComplexPeak);
    addPeakFigures(m["robust_stability_mixed"], r.stabilityMixedPeak);
}

nlohmann::ordered_json worstCaseFigures(const ControllerRobustness& r, const WorstCaseRealisation& worst) {
    return {{"gain_upper_bound", r.worstCase.gainUpperBound},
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
}

}  // namespace

nlohmann::ordered_json designMetrics(const robust_problem::RobustDesigns& designs, const plant::Structure& structure,
                                     const std::vector<double>& grid) {
    nlohmann::ordered_json metrics;
    const auto& h = designs.hinf.synthesis;
    metrics["hinf"] = {{"gamma", h.gamma},
                       {"gamma_infeasible_below", h.gammaLowerBound},
                       {"closed_loop_hinf", h.closedLoopNormAb13dd},
                       {"closed_loop_hinf_sweep", h.closedLoopNormSweep},
                       {"peak_frequency", h.peakFrequency},
                       {"sb10fd_calls", h.iterations}};
    robust::HinfOptions regularised;
    regularised.regularization = 1e-3;
    const auto shared = robust_problem::designHinf(
        robust_problem::generalizedPlant(structure, {robust_problem::SensorNoise::Shared, false}), regularised);
    metrics["hinf_shared_noise"] = {{"gamma", shared.synthesis.gamma},
                                    {"regularization", shared.synthesis.regularization},
                                    {"order", shared.controller.states()}};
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
    return metrics;
}

void addControllerMetrics(nlohmann::ordered_json& m, const robust_problem::StudyController& c,
                          const robust_problem::RobustDesigns& designs, const ControllerFindings& f) {
    const ControllerRobustness& r = f.robustness;
    m["order"] = c.controller.states();
    m["design_seconds"] = c.seconds;
    m["controller"] = c.key + ".json";
    m["unit"] = f.unit;
    m["nominal_closed_loop_hinf"] = r.nominalPeak;
    addMuBracket(m, c, designs, r);
    addMuAnalyses(m, r);
    m["mu_csv"] = "mu_" + c.key + ".csv";
    m["sampled_stable"] = {{"tied_k_b", r.sampledTied.stable}, {"independent_springs", r.sampledIndependent.stable},
                           {"samples", kSampledPlants},
                           {"worst_spectral_abscissa_tied", r.sampledTied.worstSpectralAbscissa},
                           {"worst_spectral_abscissa_independent", r.sampledIndependent.worstSpectralAbscissa}};
    m["worst_case"] = worstCaseFigures(r, f.worst);
    m["physical_loop_spectral_abscissa"] = f.physicalAbscissa;
    m["rms"] = {{"x2_nominal", f.nominal.x2}, {"fs_nominal", f.nominal.fs}, {"x2_worst", f.worstCase.x2},
                {"fs_worst", f.worstCase.fs}, {"nominal_csv", c.key + "_nominal.csv"},
                {"worst_csv", c.key + "_worst.csv"}, {"window", {kRobustWindowStart, kRobustStopTime}}};
    if (!f.nominal.divergence.empty()) m["rms"]["nominal_diverged"] = f.nominal.divergence;
    if (!f.worstCase.divergence.empty()) m["rms"]["worst_diverged"] = f.worstCase.divergence;
}

}  // namespace avcosim::master
