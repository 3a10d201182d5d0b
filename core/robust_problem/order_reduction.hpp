// Robust performance of a controller reduced by balanced truncation to every order, and the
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
    // From the full order down to 1 (or to the number of unstable controller poles, which
    // balanced truncation keeps).
    std::vector<ReducedOrderPoint> points;
    std::optional<int> smallestRobustOrder;  // smallest order with a stable loop and mu < 1
};

// plant: the uncertain generalized plant; controller: m1, m2 -> u (any names).
ReductionCurve reductionCurve(const robust::UncertainSystem& plant, const lti::StateSpace& controller,
                              const std::vector<double>& frequencies);

}  // namespace avcosim::robust_problem
