#include "core/adaptive/rls.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::adaptive {

const RlsOptions& checkedRlsOptions(const RlsOptions& o, const char* filterName) {
    const std::string name(filterName);
    if (o.order == 0) throw std::invalid_argument(name + ": order must be at least 1");
    if (!(o.forgettingFactor > 0.0 && o.forgettingFactor <= 1.0))
        throw std::invalid_argument(name + ": forgetting factor must be in (0, 1]");
    if (!(o.initialInverseCovariance > 0.0) || !std::isfinite(o.initialInverseCovariance))
        throw std::invalid_argument(name + ": initial inverse covariance must be positive and finite");
    return o;
}

Rls::Rls(const RlsOptions& options)
    : options_(checkedRlsOptions(options, "RLS")),
      weights_(Eigen::VectorXd::Zero(Eigen::Index(options.order))),
      root_(Eigen::MatrixXd::Identity(Eigen::Index(options.order), Eigen::Index(options.order)) *
            std::sqrt(options.initialInverseCovariance)),
      rootTimesRegressor_(Eigen::Index(options.order)),
      gain_(Eigen::Index(options.order)),
      guard_("RLS", options.divergenceBound) {}

double Rls::update(std::span<const double> regressor, double desired) {
    if (regressor.size() != order())
        throw std::invalid_argument("RLS::update: regressor of " + std::to_string(regressor.size()) +
                                    " values, the filter has order " + std::to_string(order()));
    if (!guard_.acceptInput(desired, "desired signal")) return 0.0;
    const auto phi = asVector(regressor);
    if (!guard_.acceptInput(phi.sum(), "regressor")) return 0.0;  // a NaN or Inf anywhere shows in the sum
    guard_.countUpdate();

    const double prediction = weights_.dot(phi);
    if (!guard_.acceptOutput(prediction)) return 0.0;
    const double error = desired - prediction;

    const double lambda = options_.forgettingFactor;
    rootTimesRegressor_.noalias() = root_.transpose() * phi;
    const double alpha = lambda + rootTimesRegressor_.squaredNorm();
    // Non-finite once the covariance has blown up (lambda < 1 with a regressor that stopped
    // exciting some direction for a long time).
    if (!guard_.acceptFinite(alpha, "phi^T P phi")) return 0.0;
    gain_.noalias() = root_ * rootTimesRegressor_;
    weights_ += (error / alpha) * gain_;
    // Potter: S <- (S - gamma g f^T / alpha) / sqrt(lambda), gamma = 1 / (1 + sqrt(lambda / alpha)),
    // which gives exactly S S^T = (P - g g^T / alpha) / lambda without any subtraction of P's.
    const double gamma = 1.0 / (1.0 + std::sqrt(lambda / alpha));
    root_.noalias() -= (gamma / alpha) * gain_ * rootTimesRegressor_.transpose();
    if (lambda != 1.0) root_ *= 1.0 / std::sqrt(lambda);

    if (!guard_.acceptWeights(weights_.norm())) return 0.0;
    return error;
}

void Rls::reset() {
    weights_.setZero();
    root_.setIdentity();
    root_ *= std::sqrt(options_.initialInverseCovariance);
    guard_.reset();
}

}  // namespace avcosim::adaptive
