// Worst-case gain of an uncertain closed loop over its whole uncertainty set (every structured
// Delta of size <= 1), with the perturbation that attains it realised and checked.
#pragma once

#include "core/robust/uncertain_system.hpp"

#include <limits>
#include <vector>

namespace avcosim::robust {

struct WorstCaseOptions {
    double relativeTolerance = 1e-3;  // of the bisections on the gain level
    // Grid frequencies (the highest local maxima of the upper bound) where the lower bound, and
    // with it the perturbation, is searched.
    int candidateFrequencies = 3;
    double maxGain = 1e6;  // levels above this count as unbounded
};

struct WorstCase {
    // At each grid frequency, the gain bound from the mu upper bound of the skewed problem
    // (infinity where robust stability is not proven).
    std::vector<double> frequencies, upperBounds;
    double gainUpperBound = 0.0;  // over the grid
    double frequency = 0.0;       // rad/s where the perturbation acts
    // sigma_max of Fu(N(j omega), delta) for the certified normalised delta (lower bound).
    double predictedGain = 0.0;
    Eigen::MatrixXcd normalizedDelta;
    UncertainValues perturbation;  // realised: parameter values and stable dynamic blocks
    lti::StateSpace closedLoop;    // substituted with `perturbation`
    // sigma_max of closedLoop at `frequency` (equals predictedGain when the realisation is exact).
    double realizedGain = 0.0;
    // The perturbation destabilises the loop (closedLoop unstable): the worst-case gain is
    // unbounded, and predictedGain is infinite.
    bool destabilizing = false;
};

// closedLoop: an uncertain system without controls, whose other signals are w -> z. Throws
// std::invalid_argument when its nominal loop is unstable or the grid is empty or has a negative
// frequency.
WorstCase worstCaseGain(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                        const WorstCaseOptions& options = {});

}  // namespace avcosim::robust
