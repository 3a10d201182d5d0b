#include "master/studies/common/unit_settings.hpp"

#include <stdexcept>

namespace avcosim::master {

namespace {

// One binding list, typed by the value given.
class Bindings {
public:
    Bindings& real(const std::string& name, double value) { return add(name, SsdType::Real, parameterText(value)); }
    Bindings& integer(const char* name, std::int64_t value) {
        return add(name, SsdType::Integer, std::to_string(value));
    }
    Bindings& boolean(const char* name, bool value) { return add(name, SsdType::Boolean, value ? "true" : "false"); }
    Bindings& text(const char* name, std::string value) { return add(name, SsdType::String, std::move(value)); }
    Bindings& reals(const char* name, const std::vector<double>& values) {
        std::string list;
        for (const double v : values) {
            if (!list.empty()) list += ',';
            list += parameterText(v);
        }
        return text(name, std::move(list));
    }
    Bindings& realIfGiven(const char* name, const std::optional<double>& value) {
        return value ? real(name, *value) : *this;
    }
    Bindings& textIfGiven(const char* name, const std::string& value) {
        return value.empty() ? *this : text(name, value);
    }
    std::vector<SsdParameter> done() { return std::move(list_); }

private:
    Bindings& add(const std::string& name, SsdType type, std::string value) {
        list_.push_back({name, type, std::move(value)});
        return *this;
    }
    std::vector<SsdParameter> list_;
};

// A filter option the unit cannot be given must keep the value the unit runs with.
void requireDefault(double value, double unitValue, const char* unit, const char* option) {
    if (value != unitValue)
        throw std::invalid_argument(std::string(unit) + " has no parameter for the option '" + option +
                                    "': it runs with " + parameterText(unitValue) + ", not " + parameterText(value));
}

std::int64_t count(std::size_t n) { return static_cast<std::int64_t>(n); }

std::string numbered(const char* prefix, std::size_t i) {
    std::string name = prefix;
    name += std::to_string(i);
    return name;
}

// The FxLMS parameters both FxLMS units declare, for either form of the filter.
void addFxlmsFilter(Bindings& b, const std::variant<adaptive::FxLmsOptions, adaptive::TransformDomainFxLmsOptions>& filter,
                    const char* unit) {
    if (const auto* plain = std::get_if<adaptive::FxLmsOptions>(&filter)) {
        requireDefault(plain->divergenceBound, adaptive::FxLmsOptions{}.divergenceBound, unit, "divergenceBound");
        b.integer("length", count(plain->length))
            .real("stepSize", plain->stepSize)
            .real("leakage", plain->leakage)
            .boolean("transformDomain", false)
            .boolean("normalised", plain->normalised)
            .real("regularisation", plain->regularisation);
        return;
    }
    const auto& td = std::get<adaptive::TransformDomainFxLmsOptions>(filter);
    const adaptive::TransformDomainFxLmsOptions defaults;
    requireDefault(td.damping, defaults.damping, unit, "damping");
    requireDefault(td.divergenceBound, defaults.divergenceBound, unit, "divergenceBound");
    b.integer("length", count(td.length))
        .real("stepSize", td.stepSize)
        .real("leakage", td.leakage)
        .boolean("transformDomain", true)
        .real("powerWindow", td.powerWindow)
        .real("regularisation", td.regularisation);
}

}  // namespace

std::vector<SsdParameter> parameterBindings(const ThreeCartPlantSettings& s) {
    Bindings b;
    b.text("structure", s.structure)
        .realIfGiven("actuatorGain", s.actuatorGain)
        .realIfGiven("actuatorPole", s.actuatorPole)
        .realIfGiven("inputDelay", s.inputDelay);
    if (s.delayBufferLength) b.integer("delayBufferLength", *s.delayBufferLength);
    // Cart i's mass is the unit's m<i>; spring i's stiffness and damping are its k<i> and b<i>.
    for (std::size_t i = 0; i < s.cartMass.size(); ++i) b.real(numbered("m", i + 1), s.cartMass[i]);
    for (std::size_t i = 0; i < s.springStiffness.size(); ++i) b.real(numbered("k", i + 1), s.springStiffness[i]);
    for (std::size_t i = 0; i < s.springDamping.size(); ++i) b.real(numbered("b", i + 1), s.springDamping[i]);
    b.realIfGiven("sensorNoiseStd", s.sensorNoiseStd);
    if (s.noiseSeed) b.integer("noiseSeed", *s.noiseSeed);
    return b.done();
}

std::vector<SsdParameter> parameterBindings(const DisturbanceSourceSettings& settings) {
    Bindings b;
    if (const auto* noise = std::get_if<ColouredNoiseDisturbance>(&settings)) {
        b.text("kind", "coloured_noise")
            .realIfGiven("noiseStd", noise->noiseStd)
            .integer("seed", static_cast<std::int64_t>(noise->seed))
            .real("filterGain", noise->filterGain)
            .real("filterPole", noise->filterPole);
    } else {
        const signal::Multisine& tones = std::get<MultisineDisturbance>(settings).tones;
        b.text("kind", "multisine")
            .reals("amplitudes", tones.amplitudes)
            .reals("frequencies", tones.frequenciesHz)
            .reals("phases", tones.phasesRad);
    }
    return b.done();
}

std::vector<SsdParameter> parameterBindings(const LtiControllerSettings& s) {
    Bindings b;
    return b.textIfGiven("controllerFile", s.controllerFile).real("enableTime", s.enableTime).done();
}

std::vector<SsdParameter> parameterBindings(const FxlmsControllerSettings& s) {
    Bindings b;
    b.text("secondaryPathFile", s.secondaryPathFile).real("enableTime", s.enableTime);
    addFxlmsFilter(b, s.filter, "FxlmsController");
    return b.textIfGiven("couplingPathFile", s.couplingPathFile).done();
}

std::vector<SsdParameter> parameterBindings(const FeedbackFxlmsControllerSettings& s) {
    Bindings b;
    b.text("secondaryPathFile", s.secondaryPathFile).real("enableTime", s.enableTime);
    addFxlmsFilter(b, s.filter, "FeedbackFxlmsController");
    return b.done();
}

std::vector<SsdParameter> parameterBindings(const RlsFeedforwardControllerSettings& s) {
    const char* unit = "RlsFeedforwardController";
    requireDefault(s.filter.divergenceBound, adaptive::RlsOptions{}.divergenceBound, unit, "divergenceBound");
    Bindings b;
    return b.text("secondaryPathFile", s.secondaryPathFile)
        .real("enableTime", s.enableTime)
        .integer("order", count(s.filter.order))
        .real("forgettingFactor", s.filter.forgettingFactor)
        .real("initialInverseCovariance", s.filter.initialInverseCovariance)
        .textIfGiven("couplingPathFile", s.couplingPathFile)
        .done();
}

std::vector<SsdParameter> parameterBindings(const NlmsIdentifierSettings& s) {
    requireDefault(s.filter.divergenceBound, adaptive::NlmsOptions{}.divergenceBound, "NlmsIdentifier",
                   "divergenceBound");
    Bindings b;
    return b.integer("length", count(s.filter.length))
        .real("stepSize", s.filter.stepSize)
        .real("regularisation", s.filter.regularisation)
        .real("excitationStd", s.excitationStd)
        .integer("seed", s.seed)
        .text("estimateFile", s.estimateFile)
        .textIfGiven("trueResponseFile", s.trueResponseFile)
        .done();
}

}  // namespace avcosim::master
