// mu of a stable system M(s) (the nominal closed loop seen by the uncertainty) over a frequency
// grid, with the robust stability margin it implies.
#pragma once

#include "core/robust/block_structure.hpp"
#include "core/lti/state_space.hpp"

#include <limits>
#include <vector>

namespace avcosim::robust {

struct MuAtFrequency {
    double frequency = 0.0;  // rad/s
    double upper = 0.0;
    double lower = 0.0;               // 0 when the lower bound was not asked for
    Eigen::VectorXd d, g;             // scalings of the upper bound
    Eigen::MatrixXcd perturbation;    // certificate of the lower bound (empty when none)
};

struct MuAnalysis {
    std::vector<MuAtFrequency> points;
    double peakUpper = 0.0, peakUpperFrequency = 0.0;
    double peakLower = 0.0, peakLowerFrequency = 0.0;
    // Every structured Delta smaller than this keeps the loop stable (on the grid).
    double guaranteedMargin() const { return peakUpper > 0.0 ? 1.0 / peakUpper : std::numeric_limits<double>::infinity(); }
    // A destabilising structured Delta of this size exists (the lower bound's certificate).
    double destabilizingSize() const { return peakLower > 0.0 ? 1.0 / peakLower : std::numeric_limits<double>::infinity(); }
};

// M must be stable, continuous-time, square of the structure's size. Throws
// std::invalid_argument otherwise.
MuAnalysis muAnalysis(const lti::StateSpace& M, const BlockStructure& blocks, const std::vector<double>& frequencies,
                      bool withLowerBound = true);

}  // namespace avcosim::robust
