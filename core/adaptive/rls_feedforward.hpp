// Filtered-reference RLS feedforward controller, optionally compensating the feedback coupling
// from the actuator to the reference sensor.
//
// Per sample, with e = d + S u as in FxLms:
//   x(n)   = measured reference - (F_hat u)(n)        (coupling removed, when F_hat is given)
//   d_hat  = e(n) - (S_hat u)(n)                       (disturbance at the error sensor)
//   w      = RLS fit of  -d_hat  by  w . x'(n),  x' = S_hat x
//   u(n)   = w . x(n)
// Fitting d_hat instead of the measured e is the "modified" filtered-reference form: the error
// is rebuilt for the current weights, which the measured e (made by older weights) is not; the
// measured form diverges when a large initial inverse covariance makes the weights move fast.
//
// The fit is done by the square-root RLS (O(N^2) per sample) or by the fast transversal filter
// (O(N)); the filtered regressor x' is a delay line of one signal, the structure the fast form needs.
#pragma once

#include "core/adaptive/coupling_compensator.hpp"
#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/fast_rls.hpp"
#include "core/adaptive/filtered_reference.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/rls.hpp"

#include <optional>
#include <variant>
#include <vector>

namespace avcosim::adaptive {

// Which least-squares filter fits the weights. They minimise the same cost; at lambda < 1 their
// priors differ slightly (see FastRls).
enum class RlsAlgorithm { squareRoot, fast };

class RlsFeedforward {
public:
    // couplingPathEstimate empty: the reference is used as measured.
    // Throws std::invalid_argument for bad options or a non-finite path estimate.
    RlsFeedforward(const RlsOptions& options, const std::vector<double>& secondaryPathEstimate,
                   std::vector<double> couplingPathEstimate = {}, RlsAlgorithm algorithm = RlsAlgorithm::fast);

    // One sample: measured reference and residual in, control out (0 once failed).
    double step(double measuredReference, double error);
    // Open loop (no control sent), before the first step(): takes the reference in without
    // adapting, so that the first fit has full regressors of exact filtered values. Started
    // without it, the first rows lack the secondary-path estimate's length of filtered history
    // and the filter's length of regressor, and with lambda = 1 they weigh on the fit for ever
    // (13 dB lost at 140 taps on the adaptive study's plant).
    void observe(double measuredReference);

    double compensatedReference() const { return compensated_; }
    std::span<const double> weights() const;
    RlsAlgorithm algorithm() const { return squareRootFilter() ? RlsAlgorithm::squareRoot : RlsAlgorithm::fast; }
    FilterStatus status() const;
    const std::string& message() const;
    void reset();

    // The engaged filter (the other one is null).
    Rls* squareRootFilter() { return std::get_if<Rls>(&rls_); }
    FastRls* fastFilter() { return std::get_if<FastRls>(&rls_); }
    const Rls* squareRootFilter() const { return std::get_if<Rls>(&rls_); }
    const FastRls* fastFilter() const { return std::get_if<FastRls>(&rls_); }
    FilteredReference& regressors() { return regressors_; }
    PathContribution& secondaryPath() { return secondaryPath_; }
    CouplingCompensator* coupling() { return coupling_ ? &*coupling_ : nullptr; }
    const FilteredReference& regressors() const { return regressors_; }
    const PathContribution& secondaryPath() const { return secondaryPath_; }
    const CouplingCompensator* coupling() const { return coupling_ ? &*coupling_ : nullptr; }

private:
    FilterStatus filterStatus() const;

    std::variant<Rls, FastRls> rls_;
    FilteredReference regressors_;
    PathContribution secondaryPath_;
    std::optional<CouplingCompensator> coupling_;
    DivergenceGuard guard_;  // inputs and control; the weights are watched by rls_
    double compensated_ = 0.0;
};

}  // namespace avcosim::adaptive
