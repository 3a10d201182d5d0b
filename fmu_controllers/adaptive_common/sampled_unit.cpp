#include "adaptive_common/sampled_unit.hpp"

#include "adaptive/unit_support.hpp"

namespace avcosim::controllers {

using namespace avcosim::fmi;

void requireSamplePeriod(double h, const std::string& unitName) {
    if (auto why = adaptive::samplePeriodMismatch(h, adaptive::studySampleRate, unitName)) throw UnitError(*why);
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
                                 .description = "FIR file of the secondary-path estimate u -> e (relative to "
                                                "resources/ or absolute)"});
    declareEnableTime(r, enableTime);
}

adaptive::FxLmsOptions FxlmsParameters::options(const std::string& unitName) const {
    if (length < 1) throw UnitError(unitName + ": length must be at least 1, not " + std::to_string(length));
    return {.length = std::size_t(length), .stepSize = stepSize, .leakage = leakage, .normalised = normalised,
            .regularisation = regularisation};
}

std::vector<double> FxlmsParameters::secondaryPath(const Context& context, const std::string& unitName) const {
    return loadPathParameter(context, secondaryPathFile, "secondaryPathFile", unitName);
}

std::vector<double> loadPathParameter(const Context& context, const std::string& fileName,
                                      const std::string& parameterName, const std::string& unitName) {
    try {
        return adaptive::loadPathEstimate(fileName, context.resourceDirectory(), parameterName,
                                          adaptive::studySampleRate);
    } catch (const std::exception& e) {
        throw UnitError(unitName + ": " + e.what());
    }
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
