#include "master/studies/common/control_cases.hpp"

#include "master/studies/common/study_systems.hpp"
#include "master/studies/common/unit_settings.hpp"

#include <cmath>
#include <numbers>

namespace avcosim::master {

namespace {

// The transform-domain forms' settings beside the case's length and step: bin powers averaged
// over one second, floor 1e-3 of the mean bin power (a bin 30 dB below the mean still gets its
// full normalisation, a bin holding only sensor noise does not get a step of 1 / ~0).
constexpr double kPowerWindow = 1600.0, kBinRegularisation = 1e-3;
// eps of the plain forms' normalised step.
constexpr double kNormalisedRegularisation = 1e-6;

signal::Multisine colouredSines(std::vector<double> amplitudes, std::vector<double> frequencies,
                                std::uint64_t seed) {
    signal::Multisine m{std::move(amplitudes), std::move(frequencies), {}};
    m.phasesRad = signal::randomPhases(m.amplitudes.size(), seed);
    m.validate();
    return coloured(m, kWdistGain, kWdistPole);
}

adaptive::FxLmsOptions fxlmsOptions(const ControlCase& c) {
    return {.length = c.length, .stepSize = c.stepSize, .leakage = 1.0, .normalised = true,
            .regularisation = kNormalisedRegularisation};
}

adaptive::TransformDomainFxLmsOptions transformDomainOptions(const ControlCase& c) {
    return {.length = c.length, .stepSize = c.stepSize, .powerWindow = kPowerWindow,
            .regularisation = kBinRegularisation};
}

adaptive::RlsOptions rlsOptions(const ControlCase& c) {
    return {.order = c.length, .forgettingFactor = c.forgettingFactor,
            .initialInverseCovariance = c.initialInverseCovariance};
}

decltype(auto) makeFilter(const ControlCase& c, const PathEstimates& e) {
    using Filter = std::variant<adaptive::FxLms, adaptive::FeedbackFxLms, adaptive::TransformDomainFxLms,
                                adaptive::FeedbackTransformDomainFxLms, adaptive::RlsFeedforward>;
    const auto coupling = c.compensateCoupling ? e.coupling : std::vector<double>{};
    switch (c.kind) {
    case ControllerKind::fxlms:
        if (c.transformDomain)
            return Filter(std::in_place_type<adaptive::TransformDomainFxLms>, transformDomainOptions(c), e.secondary,
                          coupling);
        return Filter(std::in_place_type<adaptive::FxLms>, fxlmsOptions(c), e.secondary);
    case ControllerKind::feedbackFxlms:
        if (c.transformDomain)
            return Filter(std::in_place_type<adaptive::FeedbackTransformDomainFxLms>, transformDomainOptions(c),
                          e.secondary);
        return Filter(std::in_place_type<adaptive::FeedbackFxLms>, fxlmsOptions(c), e.secondary);
    case ControllerKind::rls: break;
    }
    return Filter(std::in_place_type<adaptive::RlsFeedforward>, rlsOptions(c), e.secondary, coupling);
}

}  // namespace

signal::Multisine coloured(const signal::Multisine& m, double gain, double pole) {
    signal::Multisine out = m;
    for (std::size_t i = 0; i < out.amplitudes.size(); ++i) {
        const double w = 2.0 * std::numbers::pi * out.frequenciesHz[i];
        out.amplitudes[i] *= gain / std::hypot(w, pole);
        out.phasesRad[i] -= std::atan2(w, pole);
    }
    return out;
}

std::vector<ControlCase> controlCases(std::uint64_t seed) {
    std::vector<double> harmonics, ones(24, 1.0);
    for (int k = 1; k <= 24; ++k) harmonics.push_back(5.0 * k);
    const std::vector<double> six{10, 15, 20, 30, 50, 60};
    const auto feedforward = colouredSines(ones, harmonics, seed);
    const auto feedback = colouredSines({0.9, 0.8, 0.75, 0.5, 0.4, 0.2}, six, seed + 1);
    const auto rls = colouredSines({0.6, 0.5, 0.45, 0.3, 0.2, 0.1}, six, seed + 2);
    // Plain forms: step normalised by the filtered-reference power, mu = 0.002 (the study's plain
    // steps 2.5e-7 and 1.8e-7 belong to its unit-norm FIR models; 0.01 diverged).
    // Transform-domain forms: mu = 0.5, a quarter of the bound 2 of the modified form, each bin's
    // time constant about L / mu = 2L samples (0.8 s at 640). The feedforward filter gets 640
    // features, two periods of the 5 Hz fundamental, so that every harmonic sits on a DFT bin; at
    // the study's 500 the harmonics fall between bins (3.2 Hz apart), the transform no longer
    // separates them, and convergence is far slower (the 500-feature row shows it). The feedback
    // form gets 640 too, which puts all six of its tones on bins (2.5 Hz apart); at Annex C2's 800
    // (bins 2 Hz apart) 15 Hz falls between two, and that row stayed 3.5 dB below the best fixed
    // filter of its length on the continuous plant (47.1 against 51.0 dB).
    const auto feedforwardCase = [&](std::string key, std::string title, std::size_t length, double step,
                                     bool transformDomain) {
        return ControlCase{.key = std::move(key), .title = std::move(title), .kind = ControllerKind::fxlms,
                           .disturbance = feedforward, .toneFrequencies = harmonics, .length = length,
                           .stepSize = step, .transformDomain = transformDomain,
                           .compensateCoupling = transformDomain, .studyAttenuationDb = 26.4};
    };
    const auto feedbackCase = [&](std::string key, std::string title, std::size_t length, double step,
                                  bool transformDomain) {
        return ControlCase{.key = std::move(key), .title = std::move(title), .kind = ControllerKind::feedbackFxlms,
                           .disturbance = feedback, .toneFrequencies = six, .length = length, .stepSize = step,
                           .transformDomain = transformDomain, .studyAttenuationDb = 20.0};
    };
    return {
        feedforwardCase("fxlms", "feedforward FxLMS, plain, 500 (reference am1)", 500, 0.002, false),
        feedforwardCase("fxlms_td", "feedforward FxLMS, transform-domain modified, 640", 640, 0.5, true),
        feedforwardCase("fxlms_td500", "feedforward FxLMS, transform-domain modified, 500", 500, 0.5, true),
        feedbackCase("feedback_fxlms", "feedback FxLMS, plain, 800", 800, 0.002, false),
        feedbackCase("feedback_fxlms_td", "feedback FxLMS, transform-domain modified, 640", 640, 0.5, true),
        // lambda = 1 as Annex C3; p0 = 1 (a large initial inverse covariance: fast start, which the
        // modified filtered-reference form tolerates).
        ControlCase{.key = "rls", .title = "RLS feedforward with feedback-coupling compensation, 70",
                    .kind = ControllerKind::rls, .disturbance = rls, .toneFrequencies = six, .length = 70,
                    .initialInverseCovariance = 1.0, .forgettingFactor = 1.0, .compensateCoupling = true,
                    .studyAttenuationDb = 39.2},
    };
}

CoreController::CoreController(const ControlCase& c, const PathEstimates& estimates)
    : filter_(makeFilter(c, estimates)) {}

double CoreController::step(double reference, double error) {
    return std::visit(
        [&](auto& f) {
            using Filter = std::decay_t<decltype(f)>;
            if constexpr (std::is_same_v<Filter, adaptive::FeedbackFxLms> ||
                          std::is_same_v<Filter, adaptive::FeedbackTransformDomainFxLms>)
                return f.step(error);
            else
                return f.step(reference, error);
        },
        filter_);
}

void CoreController::observe(double reference, double error) {
    if (auto* f = std::get_if<adaptive::TransformDomainFxLms>(&filter_)) f->observe(reference);
    if (auto* f = std::get_if<adaptive::FeedbackTransformDomainFxLms>(&filter_)) f->observe(error);
    if (auto* f = std::get_if<adaptive::RlsFeedforward>(&filter_)) f->observe(reference);
}

adaptive::FilterStatus CoreController::status() const {
    return std::visit([](const auto& f) { return f.status(); }, filter_);
}

const std::string& CoreController::message() const {
    return std::visit([](const auto& f) -> const std::string& { return f.message(); }, filter_);
}

ControllerUnit controllerUnit(const ControlCase& c, const std::string& secondaryFile, const std::string& couplingFile,
                              double enableTime) {
    const std::string coupling = c.compensateCoupling ? couplingFile : std::string();
    using FxlmsFilter = std::variant<adaptive::FxLmsOptions, adaptive::TransformDomainFxLmsOptions>;
    const auto fxlmsFilter = [&]() -> FxlmsFilter {
        if (c.transformDomain) return transformDomainOptions(c);
        return fxlmsOptions(c);
    };
    switch (c.kind) {
    case ControllerKind::fxlms:
        return {"FxlmsController", parameterBindings(FxlmsControllerSettings{fxlmsFilter(), secondaryFile, coupling, enableTime}),
                true};
    case ControllerKind::feedbackFxlms:
        return {"FeedbackFxlmsController",
                parameterBindings(FeedbackFxlmsControllerSettings{fxlmsFilter(), secondaryFile, enableTime}), false};
    case ControllerKind::rls: break;
    }
    return {"RlsFeedforwardController",
            parameterBindings(RlsFeedforwardControllerSettings{rlsOptions(c), secondaryFile, coupling, enableTime}), true};
}

}  // namespace avcosim::master
