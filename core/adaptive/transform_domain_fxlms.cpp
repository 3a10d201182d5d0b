#include "core/adaptive/transform_domain_fxlms.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace avcosim::adaptive {

namespace {
const TransformDomainFxLmsOptions& checked(const TransformDomainFxLmsOptions& o) {
    if (o.length == 0) throw std::invalid_argument("transform-domain FxLMS: length must be at least 1");
    if (!(o.stepSize > 0.0 && o.stepSize < 2.0))
        throw std::invalid_argument("transform-domain FxLMS: step size must be in (0, 2)");
    if (!(o.leakage > 0.0 && o.leakage <= 1.0))
        throw std::invalid_argument("transform-domain FxLMS: leakage factor must be in (0, 1]");
    if (!(o.powerWindow >= 1.0) || !std::isfinite(o.powerWindow))
        throw std::invalid_argument("transform-domain FxLMS: power window must be at least one sample");
    if (!(o.regularisation > 0.0) || !std::isfinite(o.regularisation))
        throw std::invalid_argument("transform-domain FxLMS: regularisation must be positive");
    return o;
}
}  // namespace

TransformDomainFxLms::TransformDomainFxLms(const TransformDomainFxLmsOptions& options,
                                           std::vector<double> secondaryPathEstimate,
                                           std::vector<double> couplingPathEstimate)
    : options_(checked(options)),
      powerForgetting_(1.0 - 1.0 / options.powerWindow),
      secondaryFilter_(secondaryPathEstimate, "secondary-path estimate"),
      secondaryPath_(std::move(secondaryPathEstimate), "secondary-path estimate"),
      reference_(options.length, options.damping),
      filtered_(options.length, options.damping),
      weights_(options.length, 0.0),
      binPowers_(reference_.binCount(), 0.0),
      guard_("transform-domain FxLMS", options.divergenceBound) {
    if (!couplingPathEstimate.empty()) coupling_.emplace(std::move(couplingPathEstimate));
}

void TransformDomainFxLms::pushReference(double measuredReference) {
    compensated_ = coupling_ ? coupling_->compensate(measuredReference) : measuredReference;
    reference_.push(compensated_);
    filtered_.push(secondaryFilter_.filter(compensated_));
    powerWeightSum_ = powerForgetting_ * powerWeightSum_ + 1.0;
    for (std::size_t k = 0; k < binPowers_.size(); ++k)
        binPowers_[k] = powerForgetting_ * binPowers_[k] + filtered_.binPower(k);
}

double TransformDomainFxLms::step(double reference, double error) {
    if (!guard_.acceptInput(error, "error") || !guard_.acceptInput(reference, "reference")) return 0.0;
    guard_.countUpdate();
    pushReference(reference);

    const auto w = asVector(std::span<double>(weights_));
    const auto filtered = asVector(filtered_.features());
    const double disturbance = error - secondaryPath_.predicted();
    modifiedError_ = disturbance + w.dot(filtered);

    // Each feature's step: mu / (bins * (its bin's mean power + eps)), eps relative to the mean
    // over bins, so that a bin holding only noise is not driven by a step of 1 / ~0.
    double meanPower = 0.0;
    for (const double p : binPowers_) meanPower += p;
    meanPower /= double(binPowers_.size()) * powerWeightSum_;
    const double floor = options_.regularisation * meanPower + std::numeric_limits<double>::min();
    const double scale = options_.stepSize * modifiedError_ / double(binPowers_.size());
    const auto features = filtered_.features();
    for (std::size_t j = 0; j < weights_.size(); ++j) {
        const double power = binPowers_[filtered_.binOf(j)] / powerWeightSum_ + floor;
        weights_[j] = options_.leakage * weights_[j] - scale * features[j] / power;
    }
    if (!guard_.acceptWeights(w.norm())) return 0.0;

    const double control = w.dot(asVector(reference_.features()));
    if (!guard_.acceptOutput(control)) return 0.0;
    recordControl(control);
    return control;
}

void TransformDomainFxLms::recordControl(double control) {
    secondaryPath_.record(control);
    if (coupling_) coupling_->record(control);
}

void TransformDomainFxLms::observe(double reference) {
    if (!guard_.acceptInput(reference, "reference")) return;
    pushReference(reference);
    recordControl(0.0);
}

std::vector<double> TransformDomainFxLms::impulseResponse() const {
    // Feature j is sum_m r^m c_j(m) x(n-m) with c = 1 (bin 0), cos(2 pi k m / L) (Re X_k),
    // -sin(2 pi k m / L) (Im X_k), so h[m] = r^m sum_j W_j c_j(m).
    const std::size_t length = weights_.size();
    std::vector<double> h(length, 0.0);
    for (std::size_t m = 0; m < length; ++m) {
        double sum = weights_[0];
        for (std::size_t j = 1; j < length; ++j) {
            const double angle = 2.0 * std::numbers::pi * double(reference_.binOf(j) * m) / double(length);
            sum += weights_[j] * (j % 2 == 1 ? std::cos(angle) : -std::sin(angle));
        }
        h[m] = std::pow(options_.damping, double(m)) * sum;
    }
    return h;
}

void TransformDomainFxLms::reset() {
    secondaryFilter_.reset();
    secondaryPath_.reset();
    if (coupling_) coupling_->reset();
    reference_.reset();
    filtered_.reset();
    std::fill(weights_.begin(), weights_.end(), 0.0);
    std::fill(binPowers_.begin(), binPowers_.end(), 0.0);
    powerWeightSum_ = 0.0;
    modifiedError_ = compensated_ = 0.0;
    guard_.reset();
}

}  // namespace avcosim::adaptive
