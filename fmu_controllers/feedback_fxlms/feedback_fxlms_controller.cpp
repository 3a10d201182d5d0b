// FeedbackFxlmsController: feedback FxLMS in internal-model form (Annex C2). Only the residual e
// is measured; the reference is regenerated as e minus the predicted effect of the controls
// already sent (secondary-path estimate from an FIR file). Open loop (u = 0) until enableTime.
// With transformDomain the filter is FeedbackTransformDomainFxLms, which takes the residual in
// while open so that it starts with full transform windows.
#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "fmu_controllers/adaptive_common/filter_state.hpp"
#include "fmu_controllers/adaptive_common/sampled_unit.hpp"
#include "fmi/unit.hpp"

#include <optional>

namespace avcosim::controllers {

using namespace avcosim::fmi;

class FeedbackFxlmsController final : public Unit {
public:
    void declare(Registry& r) override {
        r.real(error_, {.name = "e", .causality = Causality::input, .description = "residual at the error sensor"});
        r.real(control_, {.name = "u", .causality = Causality::output,
                          .description = "control command (computed at each step from e)"});
        r.real(reference_, {.name = "regeneratedReference", .causality = Causality::output,
                            .description = "disturbance estimate e - S_hat u fed to the FxLMS filter"});
        parameters_.declare(r);
    }

    void initialize(const Context& context, double) override {
        filter_.reset();
        transformDomain_.reset();
        if (parameters_.transformDomain)
            transformDomain_.emplace(parameters_.transformDomainOptions(kName), parameters_.secondaryPath(context, kName));
        else
            filter_.emplace(parameters_.options(kName), parameters_.secondaryPath(context, kName));
        control_ = reference_ = 0.0;
    }

    void doStep(double t, double h) override {
        runSamples(t, h, kName, [this](double ti) { sample(ti); });
    }

    void saveState(StateWriter& out) const override { saveEngaged(out, filter_, transformDomain_); }
    void loadState(StateReader& in) override { loadEngaged(in, filter_, transformDomain_); }

private:
    void sample(double t) {
        const bool enabled = reachedTime(t, kSamplePeriod, parameters_.enableTime);
        if (transformDomain_) {
            if (!enabled) {
                transformDomain_->observe(error_);
                return;
            }
            control_ = transformDomain_->step(error_);
            reference_ = transformDomain_->regeneratedReference();
            requireRunning(transformDomain_->status(), transformDomain_->message());
        } else if (enabled) {
            control_ = filter_->step(error_);
            reference_ = filter_->regeneratedReference();
            requireRunning(filter_->status(), filter_->message());
        }
    }

    static constexpr const char* kName = "FeedbackFxlmsController";
    double error_ = 0.0, control_ = 0.0, reference_ = 0.0;
    // Annex C2's length; the 1600-tap estimate, which the regenerated reference needs on the
    // continuous plant (the adaptive study's settings).
    FxlmsParameters parameters_{.length = 800, .secondaryPathFile = kSecondaryPath1600.file};
    std::optional<adaptive::FeedbackFxLms> filter_;                             // plain form
    std::optional<adaptive::FeedbackTransformDomainFxLms> transformDomain_;  // or this one
};

}  // namespace avcosim::controllers

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    return avcosim::controllers::adaptiveUnitInfo(
        "FeedbackFxlmsController", "{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20403}",
        "Feedback FxLMS controller (reference regenerated from the residual), at 1600 Hz", 60.0);
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() {
    return std::make_unique<avcosim::controllers::FeedbackFxlmsController>();
}
