// Robust performance of a controller reduced by balanced truncation, order by order, and the
// smallest order that keeps robust performance (mixed mu upper bound < 1).
#pragma once

#include "robust/uncertain_system.hpp"

#include <optional>
#include <vector>

namespace avcosim::robust_problem {

struct ReducedOrderPoint {
    int order = 0;
    double muUpper = 0.0;   // mixed mu upper bound of robust performance (infinite: unstable loop)
    bool stable = false;    // nominal closed loop
};

struct ReductionCurve {
    // From the highest order evaluated down to the lowest (1, or the number of unstable
    // controller poles, which balanced truncation keeps).
    std::vector<ReducedOrderPoint> points;
    std::optional<int> smallestRobustOrder;  // smallest order with a stable loop and mu < 1
};

enum class ReductionSweep {
    EveryOrder,         // from the full order down to the lowest: the whole curve
    UpToSmallestRobust  // from the lowest order up, stopping at the first with mu < 1
};

// plant: the uncertain generalized plant; controller: m1, m2 -> u (any names). Both sweeps find
// the same smallest robust order; the second evaluates only the orders up to it.
ReductionCurve reductionCurve(const robust::UncertainSystem& plant, const lti::StateSpace& controller,
                              const std::vector<double>& frequencies, ReductionSweep sweep = ReductionSweep::EveryOrder);

}  // namespace avcosim::robust_problem
