// What the uncertainty sees of a closed loop: M = lower LFT of the uncertain plant and a
// controller, and mu over a frequency grid for robust stability (the uncertainty channels) and
// robust performance (plus a full complex block from the errors back to the disturbances).
#pragma once

#include "robust/mu_analysis.hpp"
#include "robust_problem/uncertain_plant.hpp"

#include <vector>

namespace avcosim::robust_problem {

// [uncertainty inputs, dist, noise...] -> [uncertainty outputs, e1, e2, e3] with K (m1, m2 -> u).
lti::StateSpace uncertaintyLoop(const UncertainPlant& plant, const lti::StateSpace& K);

// blocks are plant.blocks or complexified(plant.blocks). Throws std::invalid_argument when the
// nominal closed loop is unstable (mu is then meaningless).
robust::MuAnalysis robustStability(const UncertainPlant& plant, const lti::StateSpace& K,
                                   const robust::BlockStructure& blocks, const std::vector<double>& frequencies,
                                   bool withLowerBound = true);
robust::MuAnalysis robustPerformance(const UncertainPlant& plant, const lti::StateSpace& K,
                                     const robust::BlockStructure& blocks, const std::vector<double>& frequencies,
                                     bool withLowerBound = true);

// The frequency grid of the analyses: 10^-2 .. 10^3 rad/s, `points` logarithmically spaced,
// plus the natural frequencies of the lightly damped poles of the nominal loop (mu peaks there).
std::vector<double> analysisGrid(const lti::StateSpace& loop, int points = 200);

}  // namespace avcosim::robust_problem
