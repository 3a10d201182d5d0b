// Modified filtered-reference LMS in the sliding-DFT domain, with the step normalised per bin.
//
// Why: on a lightly damped secondary path the filtered reference x' = S_hat x carries its power
// at the resonances, so plain FxLMS moves the weights of every other frequency orders of
// magnitude more slowly; and the delay of S in the gradient caps the step. Here
//  - the weights act on the L features of the sliding DFT of x (same span as an L-tap FIR), and
//    each feature's step is divided by a running estimate of its bin's filtered-reference power,
//    so every bin converges at about the same rate (time constant about L / mu samples);
//  - the error is rebuilt for the current weights ("modified" filtered-x form):
//      e_mod(n) = e(n) - (S_hat u)(n) + W . X'(n),
//    the residual the current weights would have left, so the update is plain transform-domain
//    LMS on (X', -d_hat) and no longer waits for S's delay: mu in (0, 2), as NLMS.
// Same sign convention as FxLms: e = d + S u, u(n) = W . X(n). Given a feedback-coupling
// estimate, the reference is first cleared of the controls' part (CouplingCompensator), since a
// fast filter closes the coupling loop u -> reference sensor -> u and can drive it unstable.
#pragma once

#include "core/adaptive/coupling_compensator.hpp"
#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/fir_filter.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/sliding_dft.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace avcosim::adaptive {

struct TransformDomainFxLmsOptions {
    std::size_t length = 0;        // L: features (equivalent FIR taps)
    double stepSize = 0.1;         // mu in (0, 2): fraction of each bin's error removed per L samples
    double leakage = 1.0;          // in (0, 1]; 1: no leakage
    double powerWindow = 1600.0;   // samples: time constant of the per-bin power estimates, >= 1
    double regularisation = 1e-3;  // added to each bin's power, as a fraction of the mean bin power
    double damping = 1.0;          // r of the sliding DFT, in (0, 1]
    double divergenceBound = 1e12; // on |u| and ||W||
};

class TransformDomainFxLms {
public:
    // couplingPathEstimate empty: the reference is used as measured.
    // Throws std::invalid_argument for bad options or an empty / non-finite path estimate.
    TransformDomainFxLms(const TransformDomainFxLmsOptions& options, std::vector<double> secondaryPathEstimate,
                         std::vector<double> couplingPathEstimate = {});

    // One sample: measured reference x(n) and residual e(n) (made by the controls sent so far) in,
    // W updated, control u(n) out. Returns 0 once failed (see status()).
    double step(double reference, double error);
    // Open loop (u = 0): takes the reference into the transforms and power estimates without
    // adapting, so that the filter starts with full windows instead of normalising its first
    // steps by the power of a few samples.
    void observe(double reference);

    // (S_hat u)(n): what the controls already sent add to the residual now.
    double controlContribution() const { return secondaryPath_.predicted(); }
    // The error the update used at the last step.
    double modifiedError() const { return modifiedError_; }
    // The reference the filter acted on at the last step (coupling removed when compensated).
    double compensatedReference() const { return compensated_; }
    // Weights of the transform features.
    std::span<const double> weights() const { return weights_; }
    std::size_t length() const { return weights_.size(); }
    // The time-domain FIR equal to the current filter, h[m] weighing x(n-m). Allocates; for
    // inspection and tests, not for the sample loop.
    std::vector<double> impulseResponse() const;
    FilterStatus status() const { return guard_.status(); }
    const std::string& message() const { return guard_.message(); }
    void reset();

    // The full state, for saving and restoring the filter exactly.
    SlidingDft& referenceTransform() { return reference_; }
    SlidingDft& filteredTransform() { return filtered_; }
    FirFilter& secondaryPathFilter() { return secondaryFilter_; }
    PathContribution& controlPath() { return secondaryPath_; }
    CouplingCompensator* coupling() { return coupling_ ? &*coupling_ : nullptr; }
    std::vector<double>& weightVector() { return weights_; }
    std::vector<double>& binPowers() { return binPowers_; }
    double& powerWeightSum() { return powerWeightSum_; }
    const SlidingDft& referenceTransform() const { return reference_; }
    const SlidingDft& filteredTransform() const { return filtered_; }
    const FirFilter& secondaryPathFilter() const { return secondaryFilter_; }
    const PathContribution& controlPath() const { return secondaryPath_; }
    const CouplingCompensator* coupling() const { return coupling_ ? &*coupling_ : nullptr; }
    const std::vector<double>& binPowers() const { return binPowers_; }
    double powerWeightSum() const { return powerWeightSum_; }

private:
    void pushReference(double measuredReference);
    void recordControl(double control);

    TransformDomainFxLmsOptions options_;
    double powerForgetting_;         // 1 - 1 / powerWindow
    FirFilter secondaryFilter_;      // x -> x'
    PathContribution secondaryPath_; // past u -> their part of e
    std::optional<CouplingCompensator> coupling_;
    SlidingDft reference_, filtered_;
    std::vector<double> weights_;
    std::vector<double> binPowers_;  // running sums, unnormalised
    double powerWeightSum_ = 0.0;    // sum of the forgetting weights, normalises binPowers_
    double modifiedError_ = 0.0;
    double compensated_ = 0.0;
    DivergenceGuard guard_;
};

}  // namespace avcosim::adaptive
