#include "robust_problem/uncertain_plant.hpp"

#include "lti/interconnect.hpp"
#include "robust_problem/real_parameter_lft.hpp"

namespace avcosim::robust_problem {

Eigen::Index UncertainPlant::uncertaintyChannels() const { return robust::structureSize(blocks); }

UncertainPlant uncertainGeneralizedPlant(const plant::Structure& structure, const std::vector<RealParameter>& parameters,
                                         SensorNoise noise) {
    const GeneralizedPlantOptions options{noise, true};
    std::vector<std::string> names;
    for (const auto& p : parameters) names.push_back(p.name);
    const RealParameterLft pulled = pullOutRealParameters(
        [&](const std::vector<double>& deltas) {
            return generalizedPlant(applyParameters(structure, parameters, deltas), options);
        },
        names);

    UncertainPlant result;
    result.lft = pulled.lft;
    result.parameters = parameters;
    for (const auto& p : pulled.parameters) {
        result.blocks.push_back({robust::BlockKind::RepeatedReal, static_cast<int>(p.multiplicity)});
        result.blockNames.push_back(p.name);
    }
    for (const char* name : {"deltaT", "unc"}) {
        result.blocks.push_back({robust::BlockKind::ComplexFull, 1});
        result.blockNames.push_back(name);
    }
    return result;
}

robust::BlockStructure complexified(const robust::BlockStructure& blocks) {
    robust::BlockStructure result;
    for (const auto& block : blocks) {
        if (block.kind == robust::BlockKind::ComplexFull) {
            result.push_back(block);
            continue;
        }
        for (int i = 0; i < block.size; ++i) result.push_back({robust::BlockKind::ComplexFull, 1});
    }
    return result;
}

lti::StateSpace perturbedGeneralizedPlant(const plant::Structure& structure, const std::vector<RealParameter>& parameters,
                                          const std::vector<double>& deltas, lti::StateSpace deltaT, lti::StateSpace unc,
                                          SensorNoise noise) {
    const GeneralizedPlantOptions withChannels{noise, true};
    const lti::StateSpace P = generalizedPlant(applyParameters(structure, parameters, deltas), withChannels);
    deltaT.inputs = {"zT"};
    deltaT.outputs = {"wT"};
    unc.inputs = {"zunc"};
    unc.outputs = {"wunc"};
    const GeneralizedPlantOptions plain{noise, false};
    return lti::connect({P, deltaT, unc}, generalizedPlantInputs(plain), generalizedPlantOutputs(plain));
}

}  // namespace avcosim::robust_problem
