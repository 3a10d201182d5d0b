#include "studies/adaptive/control_cases.hpp"

#include "studies/adaptive/study_systems.hpp"

namespace avcosim::master::adaptive_study {

namespace {

signal::Multisine sines(std::vector<double> amplitudes, std::vector<double> frequencies, std::uint64_t seed) {
    signal::Multisine m{std::move(amplitudes), std::move(frequencies), {}};
    m.phasesRad = signal::randomPhases(m.amplitudes.size(), seed);
    m.validate();
    return m;
}

adaptive::FxLmsOptions fxlmsOptions(const ControlCase& c) {
    return {.length = c.length, .stepSize = c.stepSize, .leakage = 1.0, .normalised = true, .regularisation = 1e-6};
}

adaptive::RlsOptions rlsOptions(const ControlCase& c) {
    return {.order = c.length, .forgettingFactor = c.forgettingFactor,
            .initialInverseCovariance = c.initialInverseCovariance};
}

decltype(auto) makeFilter(const ControlCase& c, const PathEstimates& e) {
    using Filter = std::variant<adaptive::FxLms, adaptive::FeedbackFxLms, adaptive::RlsFeedforward>;
    switch (c.kind) {
    case ControllerKind::fxlms: return Filter(std::in_place_type<adaptive::FxLms>, fxlmsOptions(c), e.secondary);
    case ControllerKind::feedbackFxlms:
        return Filter(std::in_place_type<adaptive::FeedbackFxLms>, fxlmsOptions(c), e.secondary);
    case ControllerKind::rls: break;
    }
    return Filter(std::in_place_type<adaptive::RlsFeedforward>, rlsOptions(c), e.secondary,
                  c.compensateCoupling ? e.coupling : std::vector<double>{});
}

}  // namespace

std::vector<ControlCase> controlCases(std::uint64_t seed) {
    std::vector<double> harmonics, ones(24, 1.0);
    for (int k = 1; k <= 24; ++k) harmonics.push_back(5.0 * k);
    const std::vector<double> six{10, 15, 20, 30, 50, 60};
    // Normalised steps: the plain steps of Annex C (2.5e-7, 1.8e-7) belong to the study's unit-norm
    // FIR models; normalising by the filtered-reference power makes the step independent of the
    // plant's scale. 0.01 diverged (feedback FxLMS on the FIR models, FxLMS on the continuous plant);
    // 0.002, the value used, stays stable in all four loops.
    return {
        {"fxlms", "feedforward FxLMS (reference am1)", ControllerKind::fxlms, sines(ones, harmonics, seed), 500, 0.002,
         0.0, 1.0, false, 26.4},
        {"feedback_fxlms", "feedback FxLMS", ControllerKind::feedbackFxlms,
         sines({0.9, 0.8, 0.75, 0.5, 0.4, 0.2}, six, seed + 1), 800, 0.002, 0.0, 1.0, false, 20.0},
        // lambda = 1 as Annex C3; p0 = 1 (a large initial inverse covariance: fast start, which the
        // modified filtered-reference form tolerates).
        {"rls", "RLS feedforward with feedback-coupling compensation", ControllerKind::rls,
         sines({0.6, 0.5, 0.45, 0.3, 0.2, 0.1}, six, seed + 2), 70, 0.0, 1.0, 1.0, true, 39.2},
    };
}

CoreController::CoreController(const ControlCase& c, const PathEstimates& estimates)
    : filter_(makeFilter(c, estimates)) {}

double CoreController::step(double reference, double error) {
    return std::visit(
        [&](auto& f) {
            if constexpr (std::is_same_v<std::decay_t<decltype(f)>, adaptive::FeedbackFxLms>)
                return f.step(error);
            else
                return f.step(reference, error);
        },
        filter_);
}

adaptive::FilterStatus CoreController::status() const {
    return std::visit([](const auto& f) { return f.status(); }, filter_);
}

const std::string& CoreController::message() const {
    return std::visit([](const auto& f) -> const std::string& { return f.message(); }, filter_);
}

ControllerUnit controllerUnit(const ControlCase& c, const std::string& secondaryFile, const std::string& couplingFile,
                              double enableTime) {
    const auto real = SsdType::Real;
    std::vector<SsdParameter> p{{"secondaryPathFile", SsdType::String, secondaryFile},
                                {"enableTime", real, exactText(enableTime)}};
    if (c.kind == ControllerKind::rls) {
        p.push_back({"order", SsdType::Integer, std::to_string(c.length)});
        p.push_back({"forgettingFactor", real, exactText(c.forgettingFactor)});
        p.push_back({"initialInverseCovariance", real, exactText(c.initialInverseCovariance)});
        if (c.compensateCoupling) p.push_back({"couplingPathFile", SsdType::String, couplingFile});
        return {"RlsFeedforwardController", std::move(p), true};
    }
    p.push_back({"length", SsdType::Integer, std::to_string(c.length)});
    p.push_back({"stepSize", real, exactText(c.stepSize)});
    p.push_back({"normalised", SsdType::Boolean, "true"});
    p.push_back({"regularisation", real, "1e-06"});
    if (c.kind == ControllerKind::fxlms) return {"FxlmsController", std::move(p), true};
    return {"FeedbackFxlmsController", std::move(p), false};
}

}  // namespace avcosim::master::adaptive_study
