// Feedback FxLMS in internal-model-control form: with one error sensor and no reference sensor,
// the reference is regenerated as the disturbance estimate  x_hat(n) = e(n) - (S_hat u)(n),
// i.e. the residual minus what the past controls are predicted to have added, and fed to FxLMS.
// Same sign convention as FxLms: e = d + S u.
#pragma once

#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/path_contribution.hpp"

namespace avcosim::adaptive {

class FeedbackFxLms {
public:
    // Throws std::invalid_argument for bad options or an empty / non-finite path estimate.
    FeedbackFxLms(const FxLmsOptions& options, const std::vector<double>& secondaryPathEstimate);

    // One sample: residual e(n) in, control u(n) out (0 once failed).
    double step(double error);

    double regeneratedReference() const { return regenerated_; }
    std::span<const double> weights() const { return fxlms_.weights(); }
    FilterStatus status() const { return fxlms_.status(); }
    const std::string& message() const { return fxlms_.message(); }
    void reset();

    FxLms& fxlms() { return fxlms_; }
    PathContribution& controlPath() { return secondaryPath_; }
    const FxLms& fxlms() const { return fxlms_; }
    const PathContribution& controlPath() const { return secondaryPath_; }

private:
    FxLms fxlms_;
    PathContribution secondaryPath_;
    double regenerated_ = 0.0;
};

}  // namespace avcosim::adaptive
