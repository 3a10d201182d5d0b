#include "robust_problem/order_reduction.hpp"

#include "lti/stability.hpp"
#include "robust/model_reduction.hpp"
#include "robust/robust_margins.hpp"
#include "robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <limits>

namespace avcosim::robust_problem {

ReductionCurve reductionCurve(const robust::UncertainSystem& plant, const lti::StateSpace& controller,
                              const std::vector<double>& frequencies) {
    using robust_problem::kControls;
    using robust_problem::kMeasurements;
    ReductionCurve curve;
    // Balanced truncation keeps the unstable part whole: no order below its size exists.
    const int unstable = robust::balancedTruncation(controller, static_cast<int>(controller.states())).unstableStates;
    for (int order = static_cast<int>(controller.states()); order >= std::max(1, unstable); --order) {
        const lti::StateSpace reduced = robust::reduceOrder(controller, order);
        const robust::UncertainSystem loop = plant.closeLoop(reduced, kMeasurements, kControls);
        ReducedOrderPoint point{order, std::numeric_limits<double>::infinity(), lti::isStable(loop.nominal())};
        if (point.stable)
            point.muUpper = robust::robustPerformance(loop, frequencies, robust::RealParameters::AsReal, false).peakUpper;
        if (point.stable && point.muUpper < 1.0) curve.smallestRobustOrder = order;
        curve.points.push_back(point);
    }
    return curve;
}

}  // namespace avcosim::robust_problem
