#include "core/robust_problem/robust_designs.hpp"

#include "core/robust/model_reduction.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace avcosim::robust_problem {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// When no reduced order keeps mu < 1: the smallest order within this factor of the full order's mu.
constexpr double kFallbackMuRatio = 1.02;

void runDk(DkRun& run, const robust::UncertainSystem& plant, const std::vector<double>& frequencies) {
    robust::DkOptions options;
    options.frequencies = frequencies;
    options.method = run.method;
    const auto start = Clock::now();
    try {
        run.result = robust::dkIteration(plant, kMeasurements, kControls, options);
    } catch (const std::exception& e) {
        run.failure = e.what();
    }
    run.seconds = secondsSince(start);
}

const lti::StateSpace& designed(const DkRun& run) {
    return robust::optimisesMixedMu(run.method) ? run.result.bestMixedController : run.result.controller;
}

std::string describe(const DkRun& run) {
    const char* method = run.method == robust::DkMethod::ComplexMu                  ? "complex mu (DK)"
                         : run.method == robust::DkMethod::ComplexMuRepeatedScalars ? "complex mu (DK, full D on k and b)"
                         : run.method == robust::DkMethod::MixedMuDG                ? "mixed mu (D-G-K)"
                                                                                    : "mixed mu (DK weighted towards mixed mu)";
    return std::string(method) +
           (run.model == AccelerationModel::WithForceTerms ? ", accelerations with force terms" : "");
}

// Truncates `full` to the order `reduction.sweep` finds; the controller it gives.
lti::StateSpace reduce(ReducedDesign& reduction, const robust::UncertainSystem& plant, const lti::StateSpace& full,
                       const std::vector<double>& frequencies) {
    reduction.curve = reductionCurve(plant, full, frequencies, reduction.sweep);
    if (reduction.curve.points.empty()) throw std::invalid_argument("reduce: the controller has no states to truncate");
    if (reduction.curve.smallestRobustOrderFullScalings) {
        reduction.order = *reduction.curve.smallestRobustOrderFullScalings;
        reduction.choice = "smallest order with mixed mu < 1 by the bound with full scalings on k and b";
    } else {
        const double fullMu = reduction.curve.points.front().muUpper;
        reduction.order = reduction.curve.points.front().order;
        for (const auto& p : reduction.curve.points)
            if (p.stable && p.muUpper <= kFallbackMuRatio * fullMu) reduction.order = std::min(reduction.order, p.order);
        reduction.choice = "no order reaches mixed mu < 1 (the full order has " + std::to_string(fullMu) +
                           "): smallest order within 2% of the full order's mu";
    }
    return robust::reduceOrder(full, reduction.order);
}

}  // namespace

const StudyController* RobustDesigns::find(const std::string& key) const {
    const auto it = std::find_if(controllers.begin(), controllers.end(), [&](const auto& c) { return c.key == key; });
    return it == controllers.end() ? nullptr : &*it;
}

RobustDesigns designRobustControllers(const lti::StateSpace& nominal, const robust::UncertainSystem& uncertain,
                                      const robust::UncertainSystem& uncertainWithForceTerms,
                                      const std::vector<double>& frequencies) {
    using Model = AccelerationModel;
    RobustDesigns d;
    d.libraries = robust::numericalLibraries();
    d.threads = robust::parallelThreads();
    d.hinf = robust_problem::designHinf(nominal);
    d.controllers.push_back({"hinf", "H-infinity", "", d.hinf.controller, d.hinf.seconds});
    using robust::DkMethod;
    const auto dkRun = [](const char* key, const char* log, Model model, DkMethod method) {
        return DkRun{.key = key, .logFile = log, .model = model, .method = method};
    };
    // On the force-terms model D-G-K progresses slowly (mixed mu 1.60 to 1.34 over six steps in a
    // development run), so that model's mixed design is the weighted D-K iteration.
    // Annex A's complex design scales k and b as repeated complex scalars with full D, as the
    // study's toolbox does; the force-terms one keeps independent scalars (diagonal D), which the
    // build does in a quarter of the time.
    d.dkRuns = {dkRun("mu_complex", "dk_log.csv", Model::Study, DkMethod::ComplexMuRepeatedScalars),
                dkRun("mu_mixed", "dk_log_mixed.csv", Model::Study, DkMethod::MixedMuDG),
                dkRun("mu_force_terms", "dk_log_force_terms.csv", Model::WithForceTerms, DkMethod::ComplexMu),
                dkRun("mu_mixed_force_terms", "dk_log_mixed_force_terms.csv", Model::WithForceTerms,
                      DkMethod::WeightedTowardsMixedMu)};
    const auto plantOf = [&](Model model) -> const robust::UncertainSystem& {
        return model == Model::WithForceTerms ? uncertainWithForceTerms : uncertain;
    };
    for (DkRun& run : d.dkRuns) {
        runDk(run, plantOf(run.model), frequencies);
        if (run.failure.empty())
            d.controllers.push_back({run.key, describe(run), run.unitName, namedForThePlant(designed(run)), run.seconds,
                                     run.model});
    }

    // Annex A's model: the whole curve, of the mixed design (of H-infinity when DK gave none).
    // With the force terms: only up to the smallest robust order, to keep the build short.
    d.reductions = {
        {.key = "reduced", .of = "mu_mixed", .curveFile = "reduction_curve.csv", .model = Model::Study,
         .sweep = ReductionSweep::EveryOrder},
        {.key = "reduced_force_terms", .of = "mu_mixed_force_terms",
         .curveFile = "reduction_curve_force_terms.csv", .model = Model::WithForceTerms,
         .sweep = ReductionSweep::UpToSmallestRobust}};
    for (ReducedDesign& reduction : d.reductions) {
        const auto run = std::find_if(d.dkRuns.begin(), d.dkRuns.end(), [&](const auto& r) { return r.key == reduction.of; });
        const bool fromDk = run->failure.empty();
        if (!fromDk && reduction.model == Model::WithForceTerms) continue;  // no H-infinity design on that model
        if (!fromDk) reduction.of = "hinf";
        const lti::StateSpace& full = fromDk ? designed(*run) : d.hinf.synthesis.controller;
        const auto start = Clock::now();
        const lti::StateSpace reduced = reduce(reduction, plantOf(reduction.model), full, frequencies);
        d.controllers.push_back({reduction.key,
                                 (fromDk ? describe(*run) : std::string("H-infinity (no mixed-mu controller)")) +
                                     " reduced to order " + std::to_string(reduced.states()),
                                 reduction.unitName, namedForThePlant(reduced), secondsSince(start), reduction.model});
    }
    std::erase_if(d.reductions, [](const ReducedDesign& r) { return r.curve.points.empty(); });
    return d;
}

}  // namespace avcosim::robust_problem
