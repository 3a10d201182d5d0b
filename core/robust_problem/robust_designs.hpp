// The robust study's controllers: nominal H-infinity, complex mu by DK iteration, the DK
// controller of lowest mixed mu, and the smallest balanced truncation of the latter that keeps
// robust performance; each timed and named for the plant (am2, am3 -> u).
#pragma once

#include "robust_problem/order_reduction.hpp"
#include "robust/dk_iteration.hpp"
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
};

struct RobustDesigns {
    robust_problem::HinfDesign hinf;
    robust::DkResult dk;
    double dkSeconds = 0.0;
    // Why the DK iteration gave no controller (empty when it did): the study then goes on with
    // H-infinity alone and reduces that controller instead.
    std::string dkFailure;
    ReductionCurve reduction;
    // The order the reduced controller was taken at, and why (mu < 1, or the fallback when no
    // order reaches it).
    int reducedOrder = 0;
    std::string reducedChoice;
    std::vector<StudyController> controllers;  // hinf, mu_complex, mu_mixed (when DK ran), reduced
};

// nominal: the 11-state generalized plant; uncertain: the same with k, b, deltaT and unc pulled out.
RobustDesigns designRobustControllers(const lti::StateSpace& nominal, const robust::UncertainSystem& uncertain,
                                      const std::vector<double>& frequencies);

}  // namespace avcosim::robust_problem
