// Peak gain over frequency (the L-infinity norm; the H-infinity norm for a stable system),
// computed two independent ways: SLICOT AB13DD (Bruinsma-Steinbuch Hamiltonian iteration)
// and a dense frequency sweep with local refinement, so that each can check the other.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust {

struct PeakGain {
    double gain = 0.0;       // largest singular value of G(j omega) over omega
    double frequency = 0.0;  // rad/s where it is attained; +infinity when attained at omega -> inf
};

// H-infinity norm by AB13DD. Throws std::invalid_argument for an unstable or discrete system
// (the norm is then not that of a stable operator) and SlicotError when AB13DD fails.
PeakGain hinfNorm(const lti::StateSpace& sys, double relativeTolerance = 1e-10);

// L-infinity norm by AB13DD; the system may be unstable but needs no pole on the j-axis.
PeakGain linfNorm(const lti::StateSpace& sys, double relativeTolerance = 1e-10);

struct SweepOptions {
    // Bounds of the logarithmic grid; 0 chooses them from the pole magnitudes (two decades
    // beyond the slowest and the fastest pole).
    double minFrequency = 0.0;
    double maxFrequency = 0.0;
    int pointsPerDecade = 50;
    // How many of the highest local maxima of the grid are refined by golden-section search.
    int refinedPeaks = 6;
};

// Peak gain by a logarithmic grid, augmented with omega = 0, omega = infinity and the natural
// and damped frequencies of every pole (so that sharp resonances are never between two grid
// points), then golden-section refinement around the highest local maxima.
PeakGain peakGainBySweep(const lti::StateSpace& sys, const SweepOptions& options = {});

}  // namespace avcosim::robust
