// Filtered-reference LMS feedforward controller with leakage.
//
// Sign convention (physical superposition): the residual is e(n) = d(n) + (S u)(n), S the
// secondary path from the control u to the error sensor. The control is u(n) = w . x(n) and the
// update  w <- leakage * w - mu_n * e(n) * x'(n),  x' = S_hat x,  descends e^2.
// mu_n = mu (plain, as the study) or mu / (eps + ||x'||^2) when normalised.
#pragma once

#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/filtered_reference.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::adaptive {

struct FxLmsOptions {
    std::size_t length = 0;
    double stepSize = 1e-3;        // mu
    double leakage = 1.0;          // in (0, 1]; 1: no leakage
    bool normalised = false;       // divide mu by eps + ||x'||^2
    double regularisation = 1e-6;  // eps of the normalised step
    double divergenceBound = 1e12; // on |u| and ||w||
};

class FxLms {
public:
    // Throws std::invalid_argument for bad options or an empty / non-finite path estimate.
    FxLms(const FxLmsOptions& options, std::vector<double> secondaryPathEstimate);

    // One sample: takes the reference x(n) and the residual e(n) measured with the controls sent
    // so far, updates w, and returns u(n). Returns 0 once failed (see status()).
    double step(double reference, double error);

    std::span<const double> weights() const { return weights_; }
    std::size_t length() const { return weights_.size(); }
    FilterStatus status() const { return guard_.status(); }
    const std::string& message() const { return guard_.message(); }
    void reset();

    FilteredReference& regressors() { return regressors_; }
    const FilteredReference& regressors() const { return regressors_; }
    void setWeights(std::span<const double> weights);

private:
    FxLmsOptions options_;
    FilteredReference regressors_;
    std::vector<double> weights_;
    DivergenceGuard guard_;
};

}  // namespace avcosim::adaptive
