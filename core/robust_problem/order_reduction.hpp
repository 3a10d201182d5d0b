// Robust performance of a controller reduced by balanced truncation, order by order, and the
// smallest order that keeps robust performance (mixed mu upper bound < 1), by AB13MD's bound and
// by the bound with full scalings on the repeated real parameters.
#pragma once

#include "core/robust/uncertain_system.hpp"

#include <limits>
#include <optional>
#include <vector>

namespace avcosim::robust_problem {

struct ReducedOrderPoint {
    int order = 0;
    double muUpper = 0.0;   // mixed mu upper bound of robust performance (infinite: unstable loop)
    bool stable = false;    // nominal closed loop
    // The same with full scalings (robustPerformanceFullScalings), NaN where not computed: only
    // from the lowest stable order up to the first below 1.
    double muUpperFullScalings = std::numeric_limits<double>::quiet_NaN();
};

struct ReductionCurve {
    // From the highest order evaluated down to the lowest (1, or the number of unstable
    // controller poles, which balanced truncation keeps).
    std::vector<ReducedOrderPoint> points;
    std::optional<int> smallestRobustOrder;  // smallest order with a stable loop and mu < 1
    std::optional<int> smallestRobustOrderFullScalings;  // the same by the full-scaling bound
};

enum class ReductionSweep {
    EveryOrder,         // from the full order down to the lowest: the whole curve
    UpToSmallestRobust  // from the lowest order up, stopping at the first with mu < 1
};

// plant: the uncertain generalized plant; controller: m1, m2 -> u (any names). Both sweeps find
// the same smallest robust orders; the second evaluates AB13MD's bound only up to its own.
ReductionCurve reductionCurve(const robust::UncertainSystem& plant, const lti::StateSpace& controller,
                              const std::vector<double>& frequencies, ReductionSweep sweep = ReductionSweep::EveryOrder);

}  // namespace avcosim::robust_problem
