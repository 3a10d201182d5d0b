#include "core/robust_problem/uncertain_plant.hpp"

#include "core/robust_problem/study_weights.hpp"

#include <stdexcept>

namespace avcosim::robust_problem {

namespace {

// The generalized plant names its dynamic channels wT/zT and wunc/zunc; UncertainSystem expects
// the element's channel names.
void renameChannel(std::vector<std::string>& names, const std::string& from, const std::string& to) {
    for (auto& name : names)
        if (name == from) name = to;
}

}  // namespace

robust::UncertainSystem uncertainGeneralizedPlant(const plant::Structure& structure,
                                                  const std::vector<RealParameter>& parameters, SensorNoise noise,
                                                  AccelerationModel accelerations) {
    const GeneralizedPlantOptions options{noise, true, accelerations};
    std::vector<robust::ParameterRange> ranges;
    for (const auto& p : parameters) ranges.push_back({p.name, p.nominal, p.lower, p.upper});
    const robust::PulledOutParameters pulled = robust::pullOutParameters(
        [&](const std::vector<double>& values) {
            plant::Structure s = structure;
            for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i].apply(s, values[i]);
            lti::StateSpace P = generalizedPlant(s, options);
            renameChannel(P.inputs, "wT", robust::deltaInputName(kDelayElement, 1));
            renameChannel(P.outputs, "zT", robust::deltaOutputName(kDelayElement, 1));
            renameChannel(P.inputs, "wunc", robust::deltaInputName(kActuatorElement, 1));
            renameChannel(P.outputs, "zunc", robust::deltaOutputName(kActuatorElement, 1));
            return P;
        },
        ranges);
    std::vector<robust::UncertainElement> elements = pulled.parameters;
    elements.push_back(robust::complexBlock(kDelayElement, 1, kDelayUncertaintyBound));
    elements.push_back(robust::complexBlock(kActuatorElement, 1, kActuatorUncertaintyBound));
    return robust::UncertainSystem(pulled.system, std::move(elements));
}

robust::UncertainValues perturbationValues(const std::vector<RealParameter>& parameters,
                                           const std::vector<double>& values, lti::StateSpace deltaT,
                                           lti::StateSpace unc) {
    if (values.size() != parameters.size())
        throw std::invalid_argument("perturbationValues: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(parameters.size()) + " parameters");
    robust::UncertainValues result;
    for (std::size_t i = 0; i < parameters.size(); ++i) result[parameters[i].name] = values[i];
    deltaT.inputs.clear();
    deltaT.outputs.clear();
    unc.inputs.clear();
    unc.outputs.clear();
    result[kDelayElement] = std::move(deltaT);
    result[kActuatorElement] = std::move(unc);
    return result;
}

}  // namespace avcosim::robust_problem
