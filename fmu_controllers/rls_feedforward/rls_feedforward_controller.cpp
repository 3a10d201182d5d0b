// RlsFeedforwardController: filtered-reference RLS feedforward control (Annex C3) in the
// "modified" form, with optional compensation of the feedback coupling from the actuator to the
// reference sensor (coupling-path estimate from an FIR file). Open loop (u = 0) until enableTime,
// taking the reference in meanwhile so that the first fit has full regressors. The weights are
// fitted by the fast transversal RLS (O(order) per sample; cheaper than the square-root form
// from order 2 on, see bench/adaptive) or, on request, by the square-root RLS (O(order^2)).
#include "core/adaptive/rls_feedforward.hpp"
#include "fmu_controllers/adaptive_common/filter_state.hpp"
#include "fmu_controllers/adaptive_common/sampled_unit.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"
#include "fmi/unit.hpp"

#include <optional>

namespace avcosim::controllers {

using namespace avcosim::fmi;

class RlsFeedforwardController final : public Unit {
public:
    void declare(Registry& r) override {
        r.real(reference_, {.name = "x", .causality = Causality::input,
                            .description = "measured reference (carries the feedback coupling)"});
        r.real(error_, {.name = "e", .causality = Causality::input, .description = "residual at the error sensor"});
        r.real(control_, {.name = "u", .causality = Causality::output,
                          .description = "control command (computed at each step from x and e)"});
        r.real(compensated_, {.name = "compensatedReference", .causality = Causality::output,
                              .description = "reference with the predicted coupling removed (x when no coupling file)"});
        r.integer(order_, {.name = "order", .causality = Causality::parameter, .variability = Variability::fixed,
                           .description = "number of control filter taps"});
        r.real(forgettingFactor_, {.name = "forgettingFactor", .causality = Causality::parameter,
                                   .variability = Variability::fixed, .description = "lambda in (0, 1]"});
        r.real(initialInverseCovariance_, {.name = "initialInverseCovariance", .causality = Causality::parameter,
                                           .variability = Variability::fixed,
                                           .description = "p0 of P(0) = p0 I, positive"});
        r.string(secondaryPathFile_, {.name = "secondaryPathFile", .causality = Causality::parameter,
                                      .variability = Variability::fixed,
                                      .description = pathFileDescription("secondary-path estimate u -> e",
                                                                         secondaryPathFile_, "secondary")});
        r.string(couplingPathFile_, {.name = "couplingPathFile", .causality = Causality::parameter,
                                     .variability = Variability::fixed,
                                     .description = pathFileDescription("feedback-coupling estimate u -> x",
                                                                        couplingPathFile_, "coupling",
                                                                        "no compensation")});
        declareEnableTime(r, enableTime_);
        r.string(algorithm_, {.name = "algorithm", .causality = Causality::parameter, .variability = Variability::fixed,
                              .description = "least-squares filter: fast (O(order) per sample) or square_root "
                                             "(O(order^2)); the same fit (at forgettingFactor < 1 the fast form's prior is "
                                             "P(0) = p0 diag(1, lambda, ..., lambda^(order-1)))"});
    }

    void initialize(const Context& context, double) override {
        // The covariance root has order^2 entries: 2048 already takes 32 MB.
        if (order_ < 1 || order_ > kMaxOrder)
            throw UnitError("RlsFeedforwardController: order must be between 1 and " + std::to_string(kMaxOrder) +
                            ", not " + std::to_string(order_));
        if (algorithm_ != "fast" && algorithm_ != "square_root")
            throw UnitError("RlsFeedforwardController: algorithm '" + algorithm_ + "' is not one of fast, square_root");
        std::vector<double> coupling;
        if (!couplingPathFile_.empty())
            coupling = loadPathParameter(context, couplingPathFile_, "couplingPathFile", "RlsFeedforwardController");
        filter_.emplace(adaptive::RlsOptions{.order = std::size_t(order_), .forgettingFactor = forgettingFactor_,
                                             .initialInverseCovariance = initialInverseCovariance_},
                        loadPathParameter(context, secondaryPathFile_, "secondaryPathFile", "RlsFeedforwardController"),
                        std::move(coupling),
                        algorithm_ == "fast" ? adaptive::RlsAlgorithm::fast : adaptive::RlsAlgorithm::squareRoot);
        control_ = 0.0;
        compensated_ = reference_;
    }

    void doStep(double t, double h) override {
        runSamples(t, h, "RlsFeedforwardController", [this](double ti) { sample(ti); });
    }

    void saveState(StateWriter& out) const override { saveFilter(out, *filter_); }
    void loadState(StateReader& in) override { loadFilter(in, *filter_); }

private:
    void sample(double t) {
        if (!reachedTime(t, kSamplePeriod, enableTime_)) {
            filter_->observe(reference_);
            compensated_ = reference_;
            requireRunning(filter_->status(), filter_->message());
            return;
        }
        control_ = filter_->step(reference_, error_);
        compensated_ = filter_->compensatedReference();
        requireRunning(filter_->status(), filter_->message());
    }

    static constexpr int kMaxOrder = 2048;
    double reference_ = 0.0, error_ = 0.0, control_ = 0.0, compensated_ = 0.0;
    int order_ = 70;                          // Annex C3
    double forgettingFactor_ = 1.0;           // Annex C3
    // The adaptive study's p0 for its plant: a fast start, which the modified filtered-reference
    // form tolerates (Annex C3's P0 = I / 5e7 belongs to its unit-norm FIR models).
    double initialInverseCovariance_ = 1.0;
    // The adaptive study's estimates, shipped in resources/; an empty couplingPathFile: no compensation.
    std::string secondaryPathFile_ = kSecondaryPath800.file, couplingPathFile_ = kCouplingPath1600.file;
    double enableTime_ = 0.0;
    std::string algorithm_ = "fast";
    std::optional<adaptive::RlsFeedforward> filter_;
};

}  // namespace avcosim::controllers

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    return avcosim::controllers::adaptiveUnitInfo(
        "RlsFeedforwardController", "{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20404}",
        "Filtered-reference RLS feedforward controller with feedback-coupling compensation, at 1600 Hz", 60.0);
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() {
    return std::make_unique<avcosim::controllers::RlsFeedforwardController>();
}
