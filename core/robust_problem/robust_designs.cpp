#include "robust_problem/robust_designs.hpp"

#include "robust/model_reduction.hpp"
#include "robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <chrono>

namespace avcosim::robust_problem {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// When no reduced order keeps mu < 1: the smallest order within this factor of the full order's mu.
constexpr double kFallbackMuRatio = 1.02;

// One DK iteration; its failure as text, so that the study goes on without that design.
void runDk(const robust::UncertainSystem& plant, const std::vector<double>& frequencies, bool towardsMixedMu,
           robust::DkResult& result, double& seconds, std::string& failure) {
    robust::DkOptions options;
    options.frequencies = frequencies;
    options.weightTowardsMixedMu = towardsMixedMu;
    const auto start = Clock::now();
    try {
        result = robust::dkIteration(plant, kMeasurements, kControls, options);
    } catch (const std::exception& e) {
        failure = e.what();
    }
    seconds = secondsSince(start);
}

}  // namespace

RobustDesigns designRobustControllers(const lti::StateSpace& nominal, const robust::UncertainSystem& uncertain,
                                      const robust::UncertainSystem& uncertainWithForceTerms,
                                      const std::vector<double>& frequencies) {
    RobustDesigns d;
    d.hinf = robust_problem::designHinf(nominal);
    d.controllers.push_back({"hinf", "H-infinity", "HinfController", d.hinf.controller, d.hinf.seconds});

    runDk(uncertain, frequencies, false, d.dk, d.dkSeconds, d.dkFailure);
    if (d.dkFailure.empty())
        d.controllers.push_back(
            {"mu_complex", "complex mu (DK)", "MuController", namedForThePlant(d.dk.controller), d.dkSeconds});
    runDk(uncertain, frequencies, true, d.dkMixed, d.dkMixedSeconds, d.dkMixedFailure);
    if (d.dkMixedFailure.empty())
        d.controllers.push_back({"mu_mixed", "mixed mu (DK weighted towards mixed mu)", "MixedMuController",
                                 namedForThePlant(d.dkMixed.bestMixedController), d.dkMixedSeconds});
    const lti::StateSpace& full = d.dkMixedFailure.empty() ? d.dkMixed.bestMixedController : d.hinf.synthesis.controller;
    const std::string fullName = d.dkMixedFailure.empty() ? "mixed mu" : "H-infinity (no mixed-mu controller)";

    const auto reductionStart = Clock::now();
    d.reduction = reductionCurve(uncertain, full, frequencies);
    const double fullMu = d.reduction.points.front().muUpper;
    if (d.reduction.smallestRobustOrder) {
        d.reducedOrder = *d.reduction.smallestRobustOrder;
        d.reducedChoice = "smallest order with mixed mu < 1";
    } else {
        d.reducedOrder = d.reduction.points.front().order;
        for (const auto& p : d.reduction.points)
            if (p.stable && p.muUpper <= kFallbackMuRatio * fullMu) d.reducedOrder = std::min(d.reducedOrder, p.order);
        d.reducedChoice = "no order reaches mixed mu < 1 (the full order has " + std::to_string(fullMu) +
                          "): smallest order within 2% of the full order's mu";
    }
    const lti::StateSpace reduced = robust::reduceOrder(full, d.reducedOrder);
    d.controllers.push_back({"reduced", fullName + " reduced to order " + std::to_string(reduced.states()),
                             "MixedMuReducedController", namedForThePlant(reduced), secondsSince(reductionStart)});

    runDk(uncertainWithForceTerms, frequencies, false, d.dkWithForceTerms, d.dkWithForceTermsSeconds, d.dkWithForceTermsFailure);
    if (d.dkWithForceTermsFailure.empty())
        d.controllers.push_back({"mu_force_terms", "complex mu (DK), accelerations with force terms",
                                 "MuForceTermsController", namedForThePlant(d.dkWithForceTerms.controller),
                                 d.dkWithForceTermsSeconds, AccelerationModel::WithForceTerms});
    return d;
}

}  // namespace avcosim::robust_problem
