// Exponentially weighted recursive least squares: after n updates, w minimises
//   sum_i lambda^(n-i) (d(i) - w . phi(i))^2  +  lambda^n ||w||^2 / p0,
// p0 the initial inverse covariance P(0) = p0 I.
//
// The inverse covariance is kept as a square-root factor, P = S S^T (Potter's update), so it is
// symmetric and positive semi-definite by construction; the conventional update P - g g^T / a
// loses both to rounding over long runs, worst with lambda = 1 where P shrinks like 1/n.
#pragma once

#include "core/adaptive/divergence_guard.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace avcosim::adaptive {

struct RlsOptions {
    std::size_t order = 0;               // number of weights
    double forgettingFactor = 1.0;       // lambda in (0, 1]
    double initialInverseCovariance = 1; // p0 > 0
    double divergenceBound = 1e12;       // on |prediction| and ||w||
};

// The options unchanged; throws std::invalid_argument naming filterName for an order of 0, a
// forgetting factor outside (0, 1] or an initial inverse covariance that is not positive and finite.
const RlsOptions& checkedRlsOptions(const RlsOptions& options, const char* filterName);

class Rls {
public:
    // Throws std::invalid_argument for bad options.
    explicit Rls(const RlsOptions& options);

    // One update with the regressor phi (order values) and the desired value; returns the
    // a priori error d - w . phi. Returns 0 and leaves w as it was once failed (see status()).
    double update(std::span<const double> regressor, double desired);

    std::span<const double> weights() const { return {weights_.data(), std::size_t(weights_.size())}; }
    std::size_t order() const { return std::size_t(weights_.size()); }
    // P = S S^T; allocates, for inspection and tests, not for the sample loop.
    Eigen::MatrixXd inverseCovariance() const { return root_ * root_.transpose(); }
    FilterStatus status() const { return guard_.status(); }
    const std::string& message() const { return guard_.message(); }
    void reset();

    // The full state, for saving and restoring the filter exactly.
    Eigen::MatrixXd& covarianceRoot() { return root_; }
    Eigen::VectorXd& weightVector() { return weights_; }
    const Eigen::MatrixXd& covarianceRoot() const { return root_; }
    const Eigen::VectorXd& weightVector() const { return weights_; }

private:
    RlsOptions options_;
    Eigen::VectorXd weights_;
    Eigen::MatrixXd root_;  // S
    Eigen::VectorXd rootTimesRegressor_;  // f = S^T phi
    Eigen::VectorXd gain_;                // P phi = S f
    DivergenceGuard guard_;
};

}  // namespace avcosim::adaptive
