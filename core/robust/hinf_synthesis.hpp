// Optimal H-infinity output-feedback synthesis: bisection on gamma with the central controller
// of SB10FD, where a level counts as achieved only when the closed loop it gives is checked
// independently (stable, and its norm by AB13DD and by a frequency sweep within gamma).
#pragma once

#include "core/lti/state_space.hpp"

#include <string>

namespace avcosim::robust {

struct HinfOptions {
    double relativeGammaTolerance = 1e-3;  // bisection stops when upper / lower - 1 is below this
    double initialGamma = 1.0;             // first level tried; the bracket grows from it by factors of 10
    double maxGamma = 1e8;                 // give up above this level
    double minGamma = 1e-8;                // levels this small count as zero
    // A level gamma is accepted when both recomputed closed-loop norms are <= gamma (1 + this).
    double normTolerance = 1e-6;
    // Closed-loop poles must satisfy Re < -stabilityMargin.
    double stabilityMargin = 1e-9;
    // When D12 lacks full column rank (or D21 full row rank) and this is > 0, the plant is
    // regularised: errors epsilon*u are appended (or noise inputs epsilon*I on the measurements),
    // and the result says so. With 0, such a plant is an error.
    double regularization = 0.0;
};

struct HinfResult {
    lti::StateSpace controller;  // measurements -> controls
    // Lower LFT of the (regularised, if so) plant with the controller: disturbances -> errors.
    lti::StateSpace closedLoop;
    double gamma = 0.0;           // smallest level achieved and verified
    double gammaLowerBound = 0.0; // largest level found not achievable (0: none was)
    double closedLoopNormAb13dd = 0.0;
    double closedLoopNormSweep = 0.0;
    double peakFrequency = 0.0;   // rad/s of the closed-loop peak (AB13DD)
    int iterations = 0;           // SB10FD calls
    // Empty when the plant was used as given; otherwise what was added and why.
    std::string regularization;
};

// P: [w; u] -> [z; y], the last nControls inputs are controls and the last nMeasurements outputs
// are measurements. Throws std::invalid_argument for a plant that violates the assumptions of the
// formulas (naming which) and std::runtime_error when no level up to maxGamma is achieved.
HinfResult hinfSynthesis(const lti::StateSpace& P, int nMeasurements, int nControls, const HinfOptions& options = {});

}  // namespace avcosim::robust
