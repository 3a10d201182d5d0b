#include "core/adaptive/nlms.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace avcosim::adaptive {

namespace {
const NlmsOptions& checked(const NlmsOptions& o) {
    if (o.length == 0) throw std::invalid_argument("Nlms: length must be at least 1");
    if (!(o.stepSize > 0.0)) throw std::invalid_argument("Nlms: step size must be positive");
    if (!(o.regularisation >= 0.0))
        throw std::invalid_argument("Nlms: regularisation must be zero or positive");
    return o;
}
}  // namespace

Nlms::Nlms(const NlmsOptions& options)
    : options_(checked(options)),
      line_(options.length),
      weights_(options.length, 0.0),
      guard_("NLMS", options.divergenceBound) {}

double Nlms::adapt(double input, double desired) {
    if (!guard_.acceptInput(input, "input") || !guard_.acceptInput(desired, "desired signal"))
        return output_ = 0.0;
    guard_.countUpdate();
    line_.push(input);
    const auto x = asVector(line_.window());
    auto w = asVector(std::span<double>(weights_));
    output_ = w.dot(x);
    const double error = desired - output_;
    if (!guard_.acceptOutput(output_)) return output_ = 0.0;

    const double power = x.squaredNorm();
    // With eps = 0 and a silent input there is nothing to learn from this sample.
    if (power + options_.regularisation > 0.0)
        w += (options_.stepSize * error / (options_.regularisation + power)) * x;
    if (!guard_.acceptWeights(w.norm())) return output_ = 0.0;
    return error;
}

void Nlms::reset() {
    line_.clear();
    std::fill(weights_.begin(), weights_.end(), 0.0);
    output_ = 0.0;
    guard_.reset();
}

void Nlms::setWeights(std::span<const double> weights) { assignWeights(weights_, weights, "NLMS"); }

}  // namespace avcosim::adaptive
