// FxlmsController: feedforward filtered-reference LMS (Annex C1): reference x and residual e in,
// control u out, the secondary-path estimate read from an FIR file. Open loop (u = 0) until
// enableTime, as the study closes the loop halfway through the run.
#include "adaptive/fxlms.hpp"
#include "adaptive/unit_support.hpp"
#include "avcosim/fmi/unit.hpp"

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
        r.integer(length_, {.name = "length", .causality = Causality::parameter, .variability = Variability::fixed,
                            .description = "number of control filter taps"});
        r.real(stepSize_, {.name = "stepSize", .causality = Causality::parameter, .variability = Variability::fixed,
                           .description = "step size mu (divided by eps + ||x'||^2 when normalised)"});
        r.real(leakage_, {.name = "leakage", .causality = Causality::parameter, .variability = Variability::fixed,
                          .description = "leakage factor in (0, 1]; 1: no leakage"});
        r.boolean(normalised_, {.name = "normalised", .causality = Causality::parameter,
                                .variability = Variability::fixed,
                                .description = "true: normalise the step by the filtered-reference power"});
        r.real(regularisation_, {.name = "regularisation", .causality = Causality::parameter,
                                 .variability = Variability::fixed, .description = "eps of the normalised step"});
        r.string(secondaryPathFile_, {.name = "secondaryPathFile", .causality = Causality::parameter,
                                      .variability = Variability::fixed,
                                      .description = "FIR file of the secondary-path estimate u -> e (relative to "
                                                     "resources/ or absolute)"});
        r.real(enableTime_, {.name = "enableTime", .causality = Causality::parameter,
                             .variability = Variability::fixed, .unit = "s",
                             .description = "time from which the controller adapts and acts (u = 0 before)"});
    }

    void initialize(const Context& context, double) override {
        if (length_ < 1) throw UnitError("FxlmsController: length must be at least 1, not " + std::to_string(length_));
        fxlms_.emplace(adaptive::FxLmsOptions{.length = std::size_t(length_), .stepSize = stepSize_,
                                              .leakage = leakage_, .normalised = normalised_,
                                              .regularisation = regularisation_},
                       adaptive::loadPathEstimate(secondaryPathFile_, context.resourceDirectory(),
                                                  "secondaryPathFile", adaptive::studySampleRate));
        control_ = 0.0;
    }

    void doStep(double t, double h) override {
        if (auto why = adaptive::samplePeriodMismatch(h, adaptive::studySampleRate, "FxlmsController"))
            throw UnitError(*why);
        // The inputs belong to t; the control computed from them is held over [t, t + h].
        if (t < enableTime_ - 0.5 * h) return;
        control_ = fxlms_->step(reference_, error_);
        if (fxlms_->status() != adaptive::FilterStatus::running) {
            control_ = 0.0;
            throw UnitError(fxlms_->message());
        }
    }

    // canGetAndSetFMUstate is false: the layer never asks.
    void saveState(StateWriter&) const override { throw UnitError("FxlmsController: FMU state not supported"); }
    void loadState(StateReader&) override { throw UnitError("FxlmsController: FMU state not supported"); }

private:
    double reference_ = 0.0, error_ = 0.0, control_ = 0.0;
    int length_ = 500;          // Annex C1
    double stepSize_ = 2.5e-7;  // Annex C1
    double leakage_ = 1.0;
    bool normalised_ = false;
    double regularisation_ = 1e-6;
    std::string secondaryPathFile_;
    double enableTime_ = 0.0;
    std::optional<adaptive::FxLms> fxlms_;
};

}  // namespace avcosim::controllers

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    avcosim::fmi::UnitInfo info;
    info.modelName = "FxlmsController";
    info.modelIdentifier = "FxlmsController";
    info.guid = "{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20402}";
    info.description = "Feedforward filtered-reference LMS controller with leakage, at 1600 Hz";
    info.canHandleVariableCommunicationStepSize = false;
    info.canGetAndSetFMUstate = false;
    info.canSerializeFMUstate = false;
    info.units = {{.name = "s", .s = 1}};
    info.defaultExperiment = {.startTime = 0.0, .stopTime = 60.0, .stepSize = 1.0 / avcosim::adaptive::studySampleRate};
    return info;
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() {
    return std::make_unique<avcosim::controllers::FxlmsController>();
}
