// Robust stability and robust performance of a closed loop with uncertainty, as mu over a
// frequency grid (margins are 1 / peak mu: the uncertainty may grow by that factor).
#pragma once

#include "core/robust/mu_analysis.hpp"
#include "core/robust/mu_peak.hpp"
#include "core/robust/uncertain_system.hpp"

#include <vector>

namespace avcosim::robust {

// How the real parameters enter the structure: as repeated real scalars (the mixed problem), or
// covered by independent complex scalars (the complex problem of DK iteration; its mu is >= the
// mixed one).
enum class RealParameters { AsReal, AsComplex };

// Each repeated real scalar of size r replaced by r complex 1x1 blocks.
BlockStructure complexCover(const BlockStructure& blocks);

// mu of M11 (the Delta channels) of a closed loop (no controls left). The nominal loop must be
// stable (std::invalid_argument otherwise).
MuAnalysis robustStability(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                           RealParameters reals = RealParameters::AsReal, bool withLowerBound = true);

// The closed loop with zero inputs or outputs appended to its performance signals so that
// w -> z is square (a full complex performance block of size max(w, z) has the same mu).
lti::StateSpace squaredForPerformance(const UncertainSystem& closedLoop);

// mu of the whole closed loop with a full complex performance block over w -> z appended;
// robust performance holds (on the grid) when peakUpper < 1.
MuAnalysis robustPerformance(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                             RealParameters reals = RealParameters::AsReal, bool withLowerBound = true);

// The peak over frequency (mu_peak.hpp) of robustStability / robustPerformance, from their grid
// analysis `grid` of the same loop and reals.
MuPeak robustStabilityPeak(const UncertainSystem& closedLoop, const MuAnalysis& grid,
                           RealParameters reals = RealParameters::AsReal);
MuPeak robustPerformancePeak(const UncertainSystem& closedLoop, const MuAnalysis& grid,
                             RealParameters reals = RealParameters::AsReal);

// The peak over the grid of mu with full scalings on the repeated real blocks (fullScalingBound)
// of a loop, refined from an AB13MD analysis `diagonal` of the same loop and reals: frequencies
// are taken highest AB13MD bound first, until the next bound is below the refined peak (no
// refined value there can exceed it). With RealParameters::AsComplex the repeated reals count
// as repeated complex scalars with full D, where `diagonal` took independent ones: a bound for
// that smaller set, not a tighter bound of the same one.
struct FullScalingPeak {
    double upper = 0.0, frequency = 0.0;
    int frequenciesRefined = 0;
};
FullScalingPeak robustStabilityFullScalings(const UncertainSystem& closedLoop, const MuAnalysis& diagonal,
                                            RealParameters reals = RealParameters::AsReal);
FullScalingPeak robustPerformanceFullScalings(const UncertainSystem& closedLoop, const MuAnalysis& diagonal,
                                              RealParameters reals = RealParameters::AsReal);

}  // namespace avcosim::robust
