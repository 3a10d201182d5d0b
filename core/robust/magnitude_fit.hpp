// Fit of a positive magnitude curve (a D-scale over frequency) by a stable, minimum-phase,
// biproper SISO system, so that both it and its inverse can scale a plant.
#pragma once

#include "core/lti/state_space.hpp"

#include <vector>

namespace avcosim::robust {

struct MagnitudeFit {
    lti::StateSpace system;  // d(s); poles and zeros in the open left half-plane
    int order = 0;
    // Over the points, weighted (weights scaled to a largest weight of 1):
    double maxLog10Error = 0.0;  // max_k weight_k |log10 |d(j w_k)| - log10 m_k|
    double rmsLog10Error = 0.0;
};

// d(s) = g * prod of sections (s^2 + a1 s + a0)/(s^2 + b1 s + b0), plus one (s + z)/(s + p) when
// the order is odd, every coefficient kept positive (a second-order polynomial is Hurwitz iff its
// coefficients are), fitted by Levenberg-Marquardt on the log-magnitude from several starts, with
// every corner frequency kept within a decade of the grid and damping ratios in [0.1, 100].
// The squared log errors are weighted by `weights` (empty: all equal), so that the fit is accurate
// where it matters. Throws std::invalid_argument for mismatched or empty data, non-positive or
// non-finite magnitudes or frequencies, negative or non-finite weights, or a negative order.
MagnitudeFit fitMagnitude(const std::vector<double>& frequencies, const std::vector<double>& magnitudes, int order,
                          const std::vector<double>& weights = {});

// The lowest order in [0, maxOrder] whose maxLog10Error is <= tolerance; the most accurate fit
// when none is.
MagnitudeFit fitMagnitudeUpToOrder(const std::vector<double>& frequencies, const std::vector<double>& magnitudes,
                                   int maxOrder, double tolerance, const std::vector<double>& weights = {});

}  // namespace avcosim::robust
