// FxlmsController: feedforward filtered-reference LMS (Annex C1): reference x and residual e in,
// control u out, the secondary-path estimate read from an FIR file. Open loop (u = 0) until
// enableTime, as the study closes the loop halfway through the run. With transformDomain the
// filter is TransformDomainFxLms, which takes the reference in while open so that it starts with
// full transform windows, and may remove a feedback coupling from the reference.
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "fmu_controllers/adaptive_common/filter_state.hpp"
#include "fmu_controllers/adaptive_common/sampled_unit.hpp"
#include "fmi/unit.hpp"

#include <optional>

namespace avcosim::controllers {

using namespace avcosim::fmi;

class FxlmsController final : public Unit {
public:
    void declare(Registry& r) override {
        r.real(reference_, {.name = "x", .causality = Causality::input, .description = "reference signal"});
        r.real(error_, {.name = "e", .causality = Causality::input, .description = "residual at the error sensor"});
        r.real(control_, {.name = "u", .causality = Causality::output,
                          .description = "control command (computed at each step from x and e)"});
        parameters_.declare(r);
        parameters_.declareCouplingPath(r);
    }

    void initialize(const Context& context, double) override {
        fxlms_.reset();
        transformDomain_.reset();
        const auto coupling = parameters_.couplingPath(context, kName);
        if (parameters_.transformDomain)
            transformDomain_.emplace(parameters_.transformDomainOptions(kName), parameters_.secondaryPath(context, kName),
                                     coupling);
        else
            fxlms_.emplace(parameters_.options(kName), parameters_.secondaryPath(context, kName));
        control_ = 0.0;
    }

    void doStep(double t, double h) override {
        runSamples(t, h, kName, [this](double ti) { sample(ti); });
    }

    void saveState(StateWriter& out) const override { saveEngaged(out, fxlms_, transformDomain_); }
    void loadState(StateReader& in) override { loadEngaged(in, fxlms_, transformDomain_); }

private:
    // The inputs belong to t; the control computed from them is held over the sample.
    void sample(double t) {
        const bool enabled = reachedTime(t, kSamplePeriod, parameters_.enableTime);
        if (transformDomain_) {
            if (!enabled) {
                transformDomain_->observe(reference_);
                return;
            }
            control_ = transformDomain_->step(reference_, error_);
            requireRunning(transformDomain_->status(), transformDomain_->message());
        } else if (enabled) {
            control_ = fxlms_->step(reference_, error_);
            requireRunning(fxlms_->status(), fxlms_->message());
        }
    }

    static constexpr const char* kName = "FxlmsController";
    double reference_ = 0.0, error_ = 0.0, control_ = 0.0;
    FxlmsParameters parameters_;
    std::optional<adaptive::FxLms> fxlms_;                             // plain form
    std::optional<adaptive::TransformDomainFxLms> transformDomain_;  // or this one
};

}  // namespace avcosim::controllers

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    return avcosim::controllers::adaptiveUnitInfo("FxlmsController", "{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20402}",
                                                  "Feedforward filtered-reference LMS controller with leakage (plain or transform-domain modified form), at 1600 Hz",
                                                  60.0);
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() {
    return std::make_unique<avcosim::controllers::FxlmsController>();
}
