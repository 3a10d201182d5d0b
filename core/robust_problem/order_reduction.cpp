#include "core/robust_problem/order_reduction.hpp"

#include "core/lti/stability.hpp"
#include "core/robust/model_reduction.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust_problem/generalized_plant.hpp"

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

bool keepsRobustPerformance(const ReducedOrderPoint& p) { return p.stable && p.muUpper < 1.0; }

// Robust performance with full scalings.
double fullScalingMu(const robust::UncertainSystem& plant, const lti::StateSpace& controller, int order,
                     const std::vector<double>& frequencies) {
    const robust::UncertainSystem loop = plant.closeLoop(robust::reduceOrder(controller, order), kMeasurements, kControls);
    const robust::MuAnalysis diagonal = robust::robustPerformance(loop, frequencies, robust::RealParameters::AsReal);
    return robust::robustPerformanceFullScalings(loop, diagonal).upper;
}

// From the lowest stable order up to the first whose full-scaling bound is below 1 (at the latest
// the first with AB13MD's below 1, since the full-scaling bound never exceeds it).
void findSmallestWithFullScalings(ReductionCurve& curve, const robust::UncertainSystem& plant,
                                  const lti::StateSpace& controller, const std::vector<double>& frequencies) {
    for (auto p = curve.points.rbegin(); p != curve.points.rend(); ++p) {
        if (!p->stable) continue;
        p->muUpperFullScalings = fullScalingMu(plant, controller, p->order, frequencies);
        if (p->muUpperFullScalings < 1.0) {
            curve.smallestRobustOrderFullScalings = p->order;
            return;
        }
    }
}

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
            if (keepsRobustPerformance(curve.points.back())) curve.smallestRobustOrder = order;
        }
        findSmallestWithFullScalings(curve, plant, controller, frequencies);
        return curve;
    }
    for (int order = lowest; order <= full; ++order) {
        curve.points.insert(curve.points.begin(), evaluateOrder(plant, controller, order, frequencies));
        if (keepsRobustPerformance(curve.points.front())) {
            curve.smallestRobustOrder = order;
            break;
        }
    }
    findSmallestWithFullScalings(curve, plant, controller, frequencies);
    return curve;
}

}  // namespace avcosim::robust_problem
