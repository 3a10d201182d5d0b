// The robust study's controllers, each timed and named for the plant (am2, am3 -> u):
// - on Annex A's model: nominal H-infinity, complex mu by DK iteration (full D on the repeated k
//   and b), mixed mu by D-G-K iteration, and the smallest balanced truncation of the latter that
//   keeps robust performance (from the whole mu-vs-order curve);
// - on the accelerations as the plant unit measures them (the actuator force reaches am3): complex
//   mu by DK iteration, mixed mu by DK weighted towards mixed mu, and the smallest robust
//   truncation of the mixed one.
#pragma once

#include "core/robust_problem/order_reduction.hpp"
#include "core/robust/dk_iteration.hpp"
#include "core/robust/numerical_libraries.hpp"
#include "core/robust_problem/cart_model.hpp"
#include "core/robust_problem/hinf_design.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace avcosim::robust_problem {

struct StudyController {
    std::string key;             // hinf, mu_complex, mu_mixed, reduced, ...: metrics.json and file names
    std::string title;           // for tables and plots
    std::string unitName{};      // its own FMU: named by whoever packs it (empty from designRobustControllers)
    lti::StateSpace controller;  // am2, am3 -> u
    double seconds = 0.0;        // design time (reduced: the order sweep)
    // The design model it was made on (and is analysed on).
    AccelerationModel model = AccelerationModel::Study;
};

// One DK iteration of the study.
struct DkRun {
    std::string key;       // the controller it gives (a StudyController key)
    std::string unitName{};  // the controller's own FMU (as StudyController::unitName)
    std::string logFile;   // its log in results/robust
    AccelerationModel model = AccelerationModel::Study;
    robust::DkMethod method = robust::DkMethod::ComplexMu;
    robust::DkResult result{};
    double seconds = 0.0;
    // Why it gave no controller (empty when it did): the study goes on without that design.
    std::string failure{};
};

// A balanced truncation of a mixed-mu design.
struct ReducedDesign {
    std::string key;        // the controller it gives (a StudyController key)
    std::string unitName{};   // the controller's own FMU (as StudyController::unitName)
    std::string of;         // the key of the controller it truncates
    std::string curveFile;  // the mu-vs-order curve in results/robust
    AccelerationModel model = AccelerationModel::Study;
    ReductionSweep sweep = ReductionSweep::EveryOrder;
    ReductionCurve curve{};
    int order = 0;
    std::string choice{};  // why that order (mu < 1, or the fallback when no order reaches it)
};

struct RobustDesigns {
    robust_problem::HinfDesign hinf;
    std::vector<DkRun> dkRuns;             // mu_complex, mu_mixed, mu_force_terms, mu_mixed_force_terms
    std::vector<ReducedDesign> reductions; // reduced (whole curve), reduced_force_terms
    // hinf, then each design that was made, in the order above
    std::vector<StudyController> controllers;
    // The run's numerical libraries (the same from run to run on one machine) and the number of
    // threads of its frequency sweeps (which changes no design, only the times).
    robust::NumericalLibraries libraries;
    std::size_t threads = 0;

    const StudyController* find(const std::string& key) const;
};

// nominal: the 11-state generalized plant; uncertain: the same with k, b, deltaT and unc pulled
// out; uncertainWithForceTerms: uncertain with AccelerationModel::WithForceTerms.
RobustDesigns designRobustControllers(const lti::StateSpace& nominal, const robust::UncertainSystem& uncertain,
                                      const robust::UncertainSystem& uncertainWithForceTerms,
                                      const std::vector<double>& frequencies);

}  // namespace avcosim::robust_problem
