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
#pragma once

#include "adaptive/coupling_compensator.hpp"
#include "adaptive/divergence_guard.hpp"
#include "adaptive/filtered_reference.hpp"
#include "adaptive/path_contribution.hpp"
#include "adaptive/rls.hpp"

#include <optional>
#include <vector>

namespace avcosim::adaptive {

class RlsFeedforward {
public:
    // couplingPathEstimate empty: the reference is used as measured.
    // Throws std::invalid_argument for bad options or a non-finite path estimate.
    RlsFeedforward(const RlsOptions& options, const std::vector<double>& secondaryPathEstimate,
                   std::vector<double> couplingPathEstimate = {});

    // One sample: measured reference and residual in, control out (0 once failed).
    double step(double measuredReference, double error);

    double compensatedReference() const { return compensated_; }
    std::span<const double> weights() const { return rls_.weights(); }
    FilterStatus status() const;
    const std::string& message() const;
    void reset();

    Rls& rls() { return rls_; }
    FilteredReference& regressors() { return regressors_; }
    PathContribution& secondaryPath() { return secondaryPath_; }
    CouplingCompensator* coupling() { return coupling_ ? &*coupling_ : nullptr; }
    const Rls& rls() const { return rls_; }
    const FilteredReference& regressors() const { return regressors_; }
    const PathContribution& secondaryPath() const { return secondaryPath_; }
    const CouplingCompensator* coupling() const { return coupling_ ? &*coupling_ : nullptr; }

private:
    Rls rls_;
    FilteredReference regressors_;
    PathContribution secondaryPath_;
    std::optional<CouplingCompensator> coupling_;
    DivergenceGuard guard_;  // inputs and control; the weights are watched by rls_
    double compensated_ = 0.0;
};

}  // namespace avcosim::adaptive
