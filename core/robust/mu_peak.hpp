// The peak over frequency of the mu bounds of a loop, not only over a grid: a grid analysis
// (mu_analysis.hpp) brackets the largest local maxima, a golden-section search on log frequency
// maximises the bound between the neighbouring grid points of each, and the two limits omega = 0
// and omega -> infinity (M(j omega) -> D) are evaluated, so that a peak between grid points or
// outside the grid is found. The lower bound is searched the same way around the upper bound's
// peak and around its own grid peak. Every figure reported is a bound evaluated at the frequency
// reported with it (never an interpolation), so each is as certain as the bound at one frequency.
#pragma once

#include "core/robust/block_structure.hpp"
#include "core/robust/mu_analysis.hpp"
#include "core/lti/state_space.hpp"

#include <limits>

namespace avcosim::robust {

struct MuPeakOptions {
    int localMaxima = 3;               // grid maxima refined, largest first
    double frequencyTolerance = 1e-4;  // a search stops when its bracket is this narrow (relative)
};

struct MuPeak {
    double upper = 0.0, upperFrequency = 0.0;  // rad/s; infinity for the high-frequency limit
    double lower = 0.0, lowerFrequency = 0.0;
    Eigen::MatrixXcd perturbation;  // the lower bound's certificate at lowerFrequency
    double frequencyTolerance = 0.0;
    int evaluations = 0;            // frequencies evaluated beyond the grid
};

// M and blocks as the grid analysis was made with (it must hold the lower bounds for the lower
// peak to be searched). Throws std::invalid_argument for an empty grid.
MuPeak muPeak(const lti::StateSpace& M, const BlockStructure& blocks, const MuAnalysis& grid,
              const MuPeakOptions& options = {});

}  // namespace avcosim::robust
