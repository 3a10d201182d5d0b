#include "core/adaptive/feedback_fxlms.hpp"

namespace avcosim::adaptive {

FeedbackFxLms::FeedbackFxLms(const FxLmsOptions& options, const std::vector<double>& secondaryPathEstimate)
    : fxlms_(options, secondaryPathEstimate), secondaryPath_(secondaryPathEstimate, "secondary-path estimate") {}

double FeedbackFxLms::step(double error) {
    regenerated_ = error - secondaryPath_.predicted();
    const double control = fxlms_.step(regenerated_, error);
    secondaryPath_.record(control);
    return control;
}

void FeedbackFxLms::reset() {
    fxlms_.reset();
    secondaryPath_.reset();
    regenerated_ = 0.0;
}

}  // namespace avcosim::adaptive
