#include "core/adaptive/fxlms.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace avcosim::adaptive {

namespace {
const FxLmsOptions& checked(const FxLmsOptions& o) {
    if (o.length == 0) throw std::invalid_argument("FxLMS: length must be at least 1");
    if (!(o.stepSize > 0.0)) throw std::invalid_argument("FxLMS: step size must be positive");
    if (!(o.leakage > 0.0 && o.leakage <= 1.0))
        throw std::invalid_argument("FxLMS: leakage factor must be in (0, 1]");
    if (!(o.regularisation >= 0.0))
        throw std::invalid_argument("FxLMS: regularisation must be zero or positive");
    return o;
}
}  // namespace

FxLms::FxLms(const FxLmsOptions& options, std::vector<double> secondaryPathEstimate)
    : options_(checked(options)),
      regressors_(options.length, std::move(secondaryPathEstimate)),
      weights_(options.length, 0.0),
      guard_("FxLMS", options.divergenceBound) {}

double FxLms::step(double reference, double error) {
    if (!guard_.acceptInput(error, "error") || !guard_.acceptInput(reference, "reference")) return 0.0;
    guard_.countUpdate();
    regressors_.push(reference);
    auto w = asVector(std::span<double>(weights_));
    const auto filtered = asVector(regressors_.filtered());
    double mu = options_.stepSize;
    if (options_.normalised) {
        const double power = options_.regularisation + filtered.squaredNorm();
        mu = power > 0.0 ? mu / power : 0.0;
    }
    w = options_.leakage * w - (mu * error) * filtered;
    if (!guard_.acceptWeights(w.norm())) return 0.0;
    const double control = w.dot(asVector(regressors_.reference()));
    return guard_.acceptOutput(control) ? control : 0.0;
}

void FxLms::reset() {
    regressors_.reset();
    std::fill(weights_.begin(), weights_.end(), 0.0);
    guard_.reset();
}

void FxLms::setWeights(std::span<const double> weights) { assignWeights(weights_, weights, "FxLMS"); }

}  // namespace avcosim::adaptive
