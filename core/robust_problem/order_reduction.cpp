#include "robust_problem/order_reduction.hpp"

#include "lti/stability.hpp"
#include "robust/model_reduction.hpp"
#include "robust/robust_margins.hpp"
#include "robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <limits>

namespace avcosim::robust_problem {

namespace {

ReducedOrderPoint evaluateOrder(const robust::UncertainSystem& plant, const lti::StateSpace& controller, int order,
                                const std::vector<double>& frequencies) {
    const lti::StateSpace reduced = robust::reduceOrder(controller, order);
    const robust::UncertainSystem loop = plant.closeLoop(reduced, kMeasurements, kControls);
    ReducedOrderPoint point{order, std::numeric_limits<double>::infinity(), lti::isStable(loop.nominal())};
    if (point.stable)
        point.muUpper = robust::robustPerformance(loop, frequencies, robust::RealParameters::AsReal, false).peakUpper;
    return point;
}

bool robust(const ReducedOrderPoint& p) { return p.stable && p.muUpper < 1.0; }

}  // namespace

ReductionCurve reductionCurve(const robust::UncertainSystem& plant, const lti::StateSpace& controller,
                              const std::vector<double>& frequencies, ReductionSweep sweep) {
    ReductionCurve curve;
    const int full = static_cast<int>(controller.states());
    // Balanced truncation keeps the unstable part whole: no order below its size exists.
    const int lowest = std::max(1, robust::balancedTruncation(controller, full).unstableStates);
    if (sweep == ReductionSweep::EveryOrder) {
        for (int order = full; order >= lowest; --order) {
            curve.points.push_back(evaluateOrder(plant, controller, order, frequencies));
            if (robust(curve.points.back())) curve.smallestRobustOrder = order;
        }
        return curve;
    }
    for (int order = lowest; order <= full; ++order) {
        curve.points.insert(curve.points.begin(), evaluateOrder(plant, controller, order, frequencies));
        if (robust(curve.points.front())) {
            curve.smallestRobustOrder = order;
            break;
        }
    }
    return curve;
}

}  // namespace avcosim::robust_problem
