// The robust study's controllers: nominal H-infinity, complex mu by DK iteration, mixed mu by
// DK weighted towards mixed mu, and the smallest balanced truncation of the latter that keeps
// robust performance; each timed and named for the plant (am2, am3 -> u).
#pragma once

#include "robust_problem/order_reduction.hpp"
#include "robust/dk_iteration.hpp"
#include "robust_problem/cart_model.hpp"
#include "robust_problem/hinf_design.hpp"

#include <string>
#include <vector>

namespace avcosim::robust_problem {

struct StudyController {
    std::string key;             // hinf, mu_complex, mu_mixed, reduced: metrics.json and file names
    std::string title;           // for tables and plots
    std::string unitName;        // its own FMU
    lti::StateSpace controller;  // am2, am3 -> u
    double seconds = 0.0;        // design time (reduced: the whole order sweep)
    // The design model it was made on (and is analysed on).
    AccelerationModel model = AccelerationModel::Study;
};

struct RobustDesigns {
    robust_problem::HinfDesign hinf;
    robust::DkResult dk;
    double dkSeconds = 0.0;
    // Why the complex DK iteration gave no controller (empty when it did): the study goes on
    // without that design.
    std::string dkFailure;
    // DK weighted towards mixed mu (DkOptions::weightTowardsMixedMu): the mixed-mu design, which
    // is reduced. Without it the H-infinity controller is reduced instead.
    robust::DkResult dkMixed;
    double dkMixedSeconds = 0.0;
    std::string dkMixedFailure;
    // DK on the plant with the accelerations as the plant unit measures them (the force on cart 3
    // reaches am3), which Annex A's model leaves out.
    robust::DkResult dkWithForceTerms;
    double dkWithForceTermsSeconds = 0.0;
    std::string dkWithForceTermsFailure;
    ReductionCurve reduction;
    // The order the reduced controller was taken at, and why (mu < 1, or the fallback when no
    // order reaches it).
    int reducedOrder = 0;
    std::string reducedChoice;
    // hinf, mu_complex, mu_mixed (when DK ran), reduced, mu_force_terms (when its DK ran)
    std::vector<StudyController> controllers;
};

// nominal: the 11-state generalized plant; uncertain: the same with k, b, deltaT and unc pulled
// out; uncertainWithForceTerms: uncertain with AccelerationModel::WithForceTerms.
RobustDesigns designRobustControllers(const lti::StateSpace& nominal, const robust::UncertainSystem& uncertain,
                                      const robust::UncertainSystem& uncertainWithForceTerms,
                                      const std::vector<double>& frequencies);

}  // namespace avcosim::robust_problem
