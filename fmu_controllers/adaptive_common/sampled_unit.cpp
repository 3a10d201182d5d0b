#include "fmu_controllers/adaptive_common/sampled_unit.hpp"

#include "core/adaptive/study_sample_rate.hpp"
#include "fmu_controllers/adaptive_common/path_parameter.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"

#include <cmath>
#include <sstream>

namespace avcosim::controllers {

using namespace avcosim::fmi;

int samplesInStep(double h, const std::string& unitName) {
    const double samples = std::round(h / kSamplePeriod);
    // The bound keeps the count an int; a step that long (15 days) is a mistake anyway.
    if (samples >= 1.0 && samples <= 2e9 && std::abs(h - samples * kSamplePeriod) <= 1e-9 * h)
        return static_cast<int>(samples);
    std::ostringstream why;
    why.precision(12);
    why << unitName << " runs at " << adaptive::studySampleRate << " Hz and steps by whole sample periods ("
        << kSamplePeriod << " s); communication step " << h << " s refused";
    throw UnitError(why.str());
}

void requireRunning(adaptive::FilterStatus status, const std::string& message) {
    if (status != adaptive::FilterStatus::running) throw UnitError(message);
}

void declareEnableTime(Registry& r, double& enableTime) {
    r.real(enableTime, {.name = "enableTime", .causality = Causality::parameter, .variability = Variability::fixed,
                        .unit = "s",
                        .description = "time from which the controller adapts and acts (u = 0 before)"});
}

void FxlmsParameters::declare(Registry& r) {
    r.integer(length, {.name = "length", .causality = Causality::parameter, .variability = Variability::fixed,
                       .description = "number of control filter taps"});
    r.real(stepSize, {.name = "stepSize", .causality = Causality::parameter, .variability = Variability::fixed,
                      .description = "step size mu (divided by eps + ||x'||^2 when normalised)"});
    r.real(leakage, {.name = "leakage", .causality = Causality::parameter, .variability = Variability::fixed,
                     .description = "leakage factor in (0, 1]; 1: no leakage"});
    r.boolean(normalised, {.name = "normalised", .causality = Causality::parameter,
                           .variability = Variability::fixed,
                           .description = "true: normalise the step by the filtered-reference power"});
    r.real(regularisation, {.name = "regularisation", .causality = Causality::parameter,
                            .variability = Variability::fixed, .description = "eps of the normalised step"});
    r.string(secondaryPathFile, {.name = "secondaryPathFile", .causality = Causality::parameter,
                                 .variability = Variability::fixed,
                                 .description = pathFileDescription("secondary-path estimate u -> e",
                                                                    secondaryPathFile, "secondary")});
    declareEnableTime(r, enableTime);
    r.boolean(transformDomain, {.name = "transformDomain", .causality = Causality::parameter,
                                .variability = Variability::fixed,
                                .description = "true: modified filtered-x LMS on the sliding DFT of the reference, "
                                               "step normalised per bin (stepSize in (0, 2), regularisation a "
                                               "fraction of the mean bin power)"});
    r.real(powerWindow, {.name = "powerWindow", .causality = Causality::parameter,
                         .variability = Variability::fixed,
                         .description = "transform-domain form: time constant of the per-bin power estimates, "
                                        "in samples"});
}

void FxlmsParameters::declareCouplingPath(Registry& r) {
    r.string(couplingPathFile, {.name = "couplingPathFile", .causality = Causality::parameter,
                                .variability = Variability::fixed,
                                .description = "transform-domain form: " +
                                               pathFileDescription("feedback-coupling estimate u -> x, removed "
                                                                   "from the reference",
                                                                   couplingPathFile, "coupling",
                                                                   "the reference as measured")});
}

std::size_t filterLength(int value, const std::string& unitName, const char* parameterName) {
    if (value < 1 || value > kMaxFilterLength)
        throw UnitError(unitName + ": " + parameterName + " must be between 1 and " + std::to_string(kMaxFilterLength) +
                        " taps, not " + std::to_string(value));
    return std::size_t(value);
}

adaptive::TransformDomainFxLmsOptions FxlmsParameters::transformDomainOptions(const std::string& unitName) const {
    return {.length = filterLength(length, unitName, "length"), .stepSize = stepSize, .leakage = leakage,
            .powerWindow = powerWindow, .regularisation = regularisation};
}

std::vector<double> FxlmsParameters::couplingPath(const Context& context, const std::string& unitName) const {
    if (couplingPathFile.empty()) return {};
    if (!transformDomain)
        throw UnitError(unitName + ": couplingPathFile is used by the transform-domain form only (transformDomain)");
    return loadPathParameter(context, couplingPathFile, "couplingPathFile", unitName);
}

adaptive::FxLmsOptions FxlmsParameters::options(const std::string& unitName) const {
    return {.length = filterLength(length, unitName, "length"), .stepSize = stepSize, .leakage = leakage,
            .normalised = normalised, .regularisation = regularisation};
}

std::vector<double> FxlmsParameters::secondaryPath(const Context& context, const std::string& unitName) const {
    return loadPathParameter(context, secondaryPathFile, "secondaryPathFile", unitName);
}

UnitInfo adaptiveUnitInfo(const std::string& modelIdentifier, const std::string& guid,
                          const std::string& description, double stopTime) {
    UnitInfo info;
    info.modelName = modelIdentifier;
    info.modelIdentifier = modelIdentifier;
    info.guid = guid;
    info.description = description;
    info.canHandleVariableCommunicationStepSize = false;
    info.canGetAndSetFMUstate = true;
    info.canSerializeFMUstate = true;
    info.units = {{.name = "s", .s = 1}};
    info.defaultExperiment = {.startTime = 0.0, .stopTime = stopTime,
                              .stepSize = 1.0 / adaptive::studySampleRate};
    return info;
}

}  // namespace avcosim::controllers
