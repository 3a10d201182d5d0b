// Robustness of one controller on the study's uncertainty: mu of robust stability and
// performance (real parameters as real and as complex), robust stability with the four springs
// and four dampers independent (mu and sampled plants), and the worst case over the set.
#pragma once

#include "core/robust/mu_analysis.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust/uncertain_system.hpp"
#include "core/robust/worst_case.hpp"
#include "core/robust_problem/sampled_stability.hpp"

#include <filesystem>
#include <vector>

namespace avcosim::master {

struct ControllerRobustness {
    robust::MuAnalysis stabilityMixed, stabilityComplex, performanceMixed, performanceComplex;
    robust::MuAnalysis stabilityIndependentSprings;  // 8 real parameters + deltaT, unc
    // Peaks with full scalings on the repeated k and b (AB13MD's are diagonal); complex: k and b
    // as repeated complex scalars.
    robust::FullScalingPeak stabilityMixedFull, performanceMixedFull, performanceComplexFull;
    // The diagonal-scaling (AB13MD) and lower bounds refined between the grid's points.
    robust::MuPeak stabilityMixedPeak, performanceMixedPeak, performanceComplexPeak;
    robust_problem::SampledStability sampledTied, sampledIndependent;
    robust::WorstCase worstCase;  // of the tied (k, b) loop
    double nominalPeak = 0.0;     // H-infinity norm of the nominal closed loop (dist, noise -> e)
};

inline constexpr int kSampledPlants = 1000;

// tied, independent: the uncertain generalized plants; controller: m1, m2 -> u (any names).
ControllerRobustness analyseController(const robust::UncertainSystem& tied, const robust::UncertainSystem& independent,
                                       const lti::StateSpace& controller, const std::vector<double>& frequencies);

// frequency and every bound per grid point.
void writeMuCsv(const ControllerRobustness& r, const std::filesystem::path& csv);

}  // namespace avcosim::master
