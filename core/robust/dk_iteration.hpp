// mu-synthesis by DK iteration: K-step = H-infinity synthesis on the scaled plant, D-step = the
// mu upper bound's scalings over a frequency grid (increasing) fitted by stable rational functions,
// weighted by (mu / peak mu)^2 and held flat beyond the grid. Four methods (DkMethod): complex mu
// (the real parameters covered by independent complex scalars, or by repeated ones with full D),
// D-G-K towards mixed mu, and a mu-K weighting of the complex D-K step towards mixed mu.
#pragma once

#include "core/robust/hinf_synthesis.hpp"
#include "core/robust/uncertain_system.hpp"

#include <string>
#include <vector>

namespace avcosim::robust {

enum class DkMethod {
    // D-K: D of the complex bound; the iteration stops on complex mu.
    ComplexMu,
    // D-K with each repeated real parameter as a repeated complex scalar: the diagonal D of the
    // complex bound, then a full D on each repeated block, fitted to minimise the scaled peak
    // (full_d_scaling_fit.hpp). The iteration stops on the complex bound with full D on those
    // blocks (full_scaling_bound.hpp), the log's complex mu: a bound for a smaller set than
    // ComplexMu's independent scalars.
    ComplexMuRepeatedScalars,
    // D-G-K: each K-step scales the plant by a fitted D, normalises it by the last mixed peak and
    // realises a fitted G on the real channels through the J-spectral factor of its multiplier
    // (dg_scaling_fit.hpp, g_scaling_transform.hpp), so that the H-infinity norm bounds mixed mu.
    // Stops on mixed mu.
    MixedMuDG,
    // Not D-G-K: the complex D-K step with its errors and Delta outputs also weighted by a fit of
    // mixed mu / complex mu, so that the H-infinity step works where the real parameters leave mu
    // high. Stops on mixed mu.
    WeightedTowardsMixedMu,
};

// Whether the method's objective (and its chosen controller, DkResult::bestMixedController) is
// mixed mu rather than complex mu.
bool optimisesMixedMu(DkMethod method);

struct DkOptions {
    DkMethod method = DkMethod::ComplexMu;
    std::vector<double> frequencies;  // grid of the D-step and of the mu checks (required)
    int maxIterations = 8;            // K-steps after the first (unscaled) H-infinity design
    double relativeImprovement = 1e-3;  // stop when the best peak mu improves by less than this
    int maxScalingOrder = 4;          // order of each fitted D-scale, at most
    double scalingFitTolerance = 0.05;  // max log10 error accepted before trying a higher order
    bool evaluateMixedMu = true;      // mixed upper bound of each iteration's controller (required
                                      // by the two mixed methods)
    int gScalingOrder = 4;            // MixedMuDG: poles of each fitted G
    int fullScalingPoles = 2;         // ComplexMuRepeatedScalars: poles of each full D (0: constant)
    HinfOptions hinf;
};

struct DkIterationLog {
    int iteration = 0;              // 0: H-infinity on the unscaled plant
    // Complex mu upper bound of the closed loop (robust performance); with full D on the repeated
    // scalars for ComplexMuRepeatedScalars.
    double muPeak = 0.0;
    double muPeakFrequency = 0.0;
    double mixedMuPeak = 0.0;       // mixed upper bound (0 when not evaluated)
    double gamma = 0.0;             // verified gamma of the K-step on the scaled plant
    int controllerOrder = 0;
    // Order of the fitted D of each uncertainty block used in this K-step (then of the mixed-mu
    // weight, when weighted towards mixed mu).
    std::vector<int> scalingOrders;
    double scalingFitError = 0.0;   // worst weighted max log10 error of those fits
    bool closedLoopStable = false;  // nominal closed loop, checked on the unscaled plant
    double seconds = 0.0;           // K-step, analysis and the following D-step
};

struct DkResult {
    lti::StateSpace controller;   // the best (lowest complex mu) controller
    double mu = 0.0;              // its complex mu peak on the grid
    double mixedMu = 0.0;         // its mixed mu peak (0 when not evaluated)
    int bestIteration = 0;
    // The iteration whose controller has the lowest mixed mu, and that mu (when evaluated).
    int bestMixedIteration = 0;
    double bestMixedMu = 0.0;
    lti::StateSpace bestMixedController;
    std::vector<DkIterationLog> log;
    std::string stopReason;
};

// plant: the generalized plant with Delta channels; its other inputs are [w; u] (the last
// nControls are controls) and other outputs [z; y] (the last nMeasurements are measurements).
// Throws std::invalid_argument for an empty grid or inconsistent options, and what
// hinfSynthesis throws for the first design.
DkResult dkIteration(const UncertainSystem& plant, int nMeasurements, int nControls, const DkOptions& options);

}  // namespace avcosim::robust
