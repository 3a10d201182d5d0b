#include "master/studies/robust/controller_robustness.hpp"

#include "core/robust/peak_gain.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust_problem/generalized_plant.hpp"

#include <fstream>
#include <stdexcept>

namespace avcosim::master {

namespace {

constexpr unsigned kSamplingSeed = 2015;

}  // namespace

ControllerRobustness analyseController(const robust::UncertainSystem& tied, const robust::UncertainSystem& independent,
                                       const lti::StateSpace& controller, const std::vector<double>& frequencies) {
    using robust::RealParameters;
    using robust_problem::kControls;
    using robust_problem::kMeasurements;
    const robust::UncertainSystem loop = tied.closeLoop(controller, kMeasurements, kControls);
    const robust::UncertainSystem loop8 = independent.closeLoop(controller, kMeasurements, kControls);
    ControllerRobustness r;
    r.nominalPeak = robust::hinfNorm(loop.nominal()).gain;
    r.stabilityMixed = robust::robustStability(loop, frequencies, RealParameters::AsReal);
    r.stabilityComplex = robust::robustStability(loop, frequencies, RealParameters::AsComplex);
    r.performanceMixed = robust::robustPerformance(loop, frequencies, RealParameters::AsReal);
    r.performanceComplex = robust::robustPerformance(loop, frequencies, RealParameters::AsComplex);
    r.stabilityIndependentSprings = robust::robustStability(loop8, frequencies, RealParameters::AsReal);
    r.stabilityMixedFull = robust::robustStabilityFullScalings(loop, r.stabilityMixed);
    r.performanceMixedFull = robust::robustPerformanceFullScalings(loop, r.performanceMixed);
    r.performanceComplexFull = robust::robustPerformanceFullScalings(loop, r.performanceComplex, RealParameters::AsComplex);
    r.stabilityMixedPeak = robust::robustStabilityPeak(loop, r.stabilityMixed);
    r.performanceMixedPeak = robust::robustPerformancePeak(loop, r.performanceMixed);
    r.performanceComplexPeak = robust::robustPerformancePeak(loop, r.performanceComplex, RealParameters::AsComplex);
    r.sampledTied = robust_problem::sampledStability(loop, kSamplingSeed, kSampledPlants);
    r.sampledIndependent = robust_problem::sampledStability(loop8, kSamplingSeed, kSampledPlants);
    r.worstCase = robust::worstCaseGain(loop, frequencies);
    return r;
}

void writeMuCsv(const ControllerRobustness& r, const std::filesystem::path& csv) {
    std::ofstream out(csv);
    if (!out) throw std::runtime_error("cannot write " + csv.string());
    out.precision(10);
    out << "frequency,rp_mixed_upper,rp_mixed_lower,rp_complex_upper,rp_complex_lower,rs_mixed_upper,rs_mixed_lower,"
           "rs_complex_upper,rs_springs8_upper,rs_springs8_lower,worst_case_gain_upper\n";
    for (std::size_t i = 0; i < r.performanceMixed.points.size(); ++i) {
        const auto& pm = r.performanceMixed.points[i];
        out << pm.frequency << ',' << pm.upper << ',' << pm.lower << ',' << r.performanceComplex.points[i].upper << ','
            << r.performanceComplex.points[i].lower << ',' << r.stabilityMixed.points[i].upper << ','
            << r.stabilityMixed.points[i].lower << ',' << r.stabilityComplex.points[i].upper << ','
            << r.stabilityIndependentSprings.points[i].upper << ',' << r.stabilityIndependentSprings.points[i].lower << ','
            << r.worstCase.upperBounds.at(i) << '\n';
    }
}

}  // namespace avcosim::master
