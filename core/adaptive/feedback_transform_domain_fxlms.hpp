// Feedback (internal-model) form of the transform-domain modified FxLMS: with no reference
// sensor, the reference is the disturbance estimate x_hat(n) = e(n) - (S_hat u)(n), as in
// FeedbackFxLms, fed to TransformDomainFxLms, whose modified error is then x_hat + W . X'.
#pragma once

#include "core/adaptive/transform_domain_fxlms.hpp"

namespace avcosim::adaptive {

class FeedbackTransformDomainFxLms {
public:
    // Throws std::invalid_argument for bad options or an empty / non-finite path estimate.
    FeedbackTransformDomainFxLms(const TransformDomainFxLmsOptions& options,
                                 std::vector<double> secondaryPathEstimate)
        : filter_(options, std::move(secondaryPathEstimate)) {}

    // One sample: residual e(n) in, control u(n) out (0 once failed).
    double step(double error) {
        regenerated_ = error - filter_.controlContribution();
        return filter_.step(regenerated_, error);
    }

    // Open loop: see TransformDomainFxLms::observe.
    void observe(double error) {
        regenerated_ = error - filter_.controlContribution();
        filter_.observe(regenerated_);
    }

    double regeneratedReference() const { return regenerated_; }
    FilterStatus status() const { return filter_.status(); }
    const std::string& message() const { return filter_.message(); }
    void reset() {
        filter_.reset();
        regenerated_ = 0.0;
    }

    TransformDomainFxLms& filter() { return filter_; }
    const TransformDomainFxLms& filter() const { return filter_; }

private:
    TransformDomainFxLms filter_;
    double regenerated_ = 0.0;
};

}  // namespace avcosim::adaptive
