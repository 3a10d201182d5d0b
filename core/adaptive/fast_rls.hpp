// Exponentially weighted least squares in O(N) per sample for a regressor that is a tapped delay
// line of one signal, phi(n) = [x(n), x(n-1), ..., x(n-N+1)]: the stabilised fast transversal
// filter (FTF) of Slock and Kailath (IEEE Trans. Signal Processing 39(1), 1991).
//
// After updates 1..n, w minimises the same cost as Rls given the same regressors,
//   sum_i lambda^(n-i) (d(i) - w . phi(i))^2  +  lambda^n w^T Pi w,
// with the prior Pi = diag(1, lambda^-1, ..., lambda^-(N-1)) / p0: the shift-invariant prior that
// lets the order-(N+1) problem be split at its first and at its last tap alike, which the fast
// recursions rest on. At lambda = 1 it is I / p0, the prior of Rls, and both filters then give the
// same a priori errors to rounding.
//
// The first regressor may hold samples from before the first update (observe()), so that the fit
// starts with full regressors, as Rls does when given full windows, instead of prewindowed ones
// (zeros before the start). With lambda = 1 the difference never fades: the first N prewindowed
// rows, whose targets the truncated regressors cannot explain, stay in the cost for ever. Such a
// start breaks the shift structure by one rank-one term, the earliest regressor psi seen through
// the order-(N+1) problem's lower block; it is carried exactly by P(n) psi (5N more
// multiply-adds per sample, for as long as lambda^n leaves it any weight).
//
// Why this form. The control filter of a filtered-reference controller acts on the unfiltered
// reference with the weights fitted on the filtered one, so every sample needs the transversal
// weights w themselves; the FTF updates them directly (about 10N multiply-adds per sample), and
// they are also what a saved state and a report hold. The least-squares lattices (QR-decomposition
// or error-feedback) are stable at any lambda but carry reflection and regression coefficients:
// w comes out of them only by an O(N^2) conversion per sample, the cost this filter avoids.
//
// Stability. The plain FTF (7N) propagates rounding errors through an unstable mode. Here the
// backward prediction error is computed twice, from the backward predictor (b . phi) and from the
// gain (lambda beta times its last element); their difference is pure rounding error and is fed
// back into the backward predictor's update, its energy and the conversion factor (gains 2, 2
// and 1, see fast_rls.cpp), and the conversion factor of each sample is recomputed from its
// definition 1 / (1 + c . phi). The tests hold the filter against Rls and run it at lambda = 1 and
// 0.9999 and on a nearly singular coloured reference; bench/adaptive runs it over 10^7 samples.
//
// Limits, seen in development runs; the square-root form is the robust choice for both.
// (1) lambda < 1 on a reference with fewer exciting directions than taps in little noise (six
// tones in noise 60 dB below them, 16 taps, lambda 0.9999): rounding errors still grow, by about
// (1 - lambda) per sample, until a breakdown stops the filter with a message. (2) A start far from
// well-conditioned, p0 times the first regressor's energy much above 1 (about 4e5 with 140 taps
// at p0 = 1e3 on the adaptive study's filtered reference): the history term's correction cancels
// most of the gain in the first samples, their rounding errors grow, and the a priori errors
// drift from the square-root form's. At p0 = 1 with 300 taps on that reference they stay within
// 5e-9 of each other (4e-6 of their rms) over 2.6e5 samples.
#pragma once

#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/tapped_delay_line.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace avcosim::adaptive {

// Everything the recursions carry from one sample to the next but the input line.
struct FastRlsState {
    std::vector<double> weights;   // w, N
    std::vector<double> forward;   // forward prediction-error filter a, N + 1, a[0] = 1
    std::vector<double> backward;  // backward prediction-error filter b, N + 1, b[N] = 1
    std::vector<double> gain;      // c = P(n-1) phi(n) / lambda of the last update, N
    double forwardEnergy = 0.0;    // alpha, weighted sum of squared forward errors (prior included)
    double backwardEnergy = 0.0;   // beta, the same for the backward errors
    double conversion = 1.0;       // gamma = 1 / (1 + c . phi), in (0, 1]
    std::vector<double> history;      // psi, the regressor before the first update (zero: prewindowed), N
    std::vector<double> historyGain;  // P(n-1) psi, N
    double historyWeight = 0.0;       // lambda^(n-1), the weight of psi psi^T in the forward problem
    std::uint64_t updates = 0;
};

class FastRls {
public:
    // Uses order, forgettingFactor, initialInverseCovariance (p0) and divergenceBound of the
    // options. Throws std::invalid_argument for bad options (as Rls).
    explicit FastRls(const RlsOptions& options);

    // Before the first update only: shifts x into the input line without a row of the fit, so
    // that the first regressor holds it. Throws std::logic_error after the first update; a
    // non-finite x stops the filter (status nonFiniteInput).
    void observe(double x);

    // One update with the newest input sample x(n), shifted into the filter's own delay line, and
    // the desired value d(n); returns the a priori error d(n) - w . phi(n). Returns 0 and leaves w
    // as it was once failed (see status()): a non-finite input, weights or output beyond the
    // bound, or a conversion factor or prediction-error energy out of its exact range (a
    // numerical breakdown, or a forgotten prior with lambda < 1 and a dead input).
    double update(double newestInput, double desired);

    std::span<const double> weights() const { return state_.weights; }
    // phi(n), newest first: the regressor of the last update.
    std::span<const double> regressor() const { return inputs_.window().first(order()); }
    std::size_t order() const { return state_.weights.size(); }
    FilterStatus status() const { return guard_.status(); }
    const std::string& message() const { return guard_.message(); }
    void reset();

    // The full state, for saving and restoring the filter exactly. Vector sizes must be kept.
    FastRlsState& state() { return state_; }
    const FastRlsState& state() const { return state_; }
    TappedDelayLine& inputLine() { return inputs_; }  // N + 1 samples
    const TappedDelayLine& inputLine() const { return inputs_; }

private:
    // Sets the gain and conversion factor of the prior alone for the regressor in the input line.
    void startFromHistory();
    // The gain the forward prediction needs, c(n-1) with the history's rank-one term removed, and
    // its conversion factor; advances P(n-1) psi. Returns the gain (state_.gain itself without history).
    std::span<const double> forwardProblemGain(double& conversion);

    double lambda_;
    double priorPrecision_;  // 1 / p0
    FastRlsState state_;
    TappedDelayLine inputs_;            // x(n) ... x(n-N)
    std::vector<double> nextGain_;      // scratch: the first N entries of the order-(N+1) gain
    std::vector<double> forwardGain_;   // scratch: the forward problem's gain
    DivergenceGuard guard_;
};

}  // namespace avcosim::adaptive
