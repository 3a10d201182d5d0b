#include "core/robust_problem/generalized_plant.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/sum_block.hpp"
#include "core/robust_problem/cart_model.hpp"
#include "core/robust_problem/study_weights.hpp"

namespace avcosim::robust_problem {

namespace {

lti::StateSpace gain(double k, const char* input, const char* output) {
    return lti::staticGain(Eigen::MatrixXd::Constant(1, 1, k), {input}, {output});
}

}  // namespace

std::vector<std::string> generalizedPlantInputs(const GeneralizedPlantOptions& options) {
    std::vector<std::string> inputs;
    if (options.dynamicUncertaintyChannels) inputs = {"wT", "wunc"};
    inputs.push_back("dist");
    if (options.noise == SensorNoise::Independent) {
        inputs.push_back("noise1");
        inputs.push_back("noise2");
    } else {
        inputs.push_back("noise");
    }
    inputs.push_back("u");
    return inputs;
}

std::vector<std::string> generalizedPlantOutputs(const GeneralizedPlantOptions& options) {
    std::vector<std::string> outputs;
    if (options.dynamicUncertaintyChannels) outputs = {"zT", "zunc"};
    for (const char* name : {"e1", "e2", "e3", "m1", "m2"}) outputs.push_back(name);
    return outputs;
}

lti::StateSpace generalizedPlant(const plant::Structure& structure, const GeneralizedPlantOptions& options) {
    const bool shared = options.noise == SensorNoise::Shared;
    lti::StateSpace carts = lti::selectSignals(studyCartModel(structure, options.accelerations), {"am2", "am3"}, {"fs", "ds"});
    std::vector<lti::StateSpace> blocks{
        performanceWeight(),
        accelerationWeight(),
        controlWeight(),
        disturbanceColouring(),
        gain(kNoiseGainAm2, shared ? "noise" : "noise1", "nu1"),
        gain(kNoiseGainAm3, shared ? "noise" : "noise2", "nu2"),
        lti::sumblk("m1 = am2 + nu1"),
        lti::sumblk("m2 = am3 + nu2"),
    };
    if (options.dynamicUncertaintyChannels) {
        carts.inputs[0] = "fsd";  // the force after the delay's multiplicative error
        blocks.push_back(nominalActuator("ua", "fs"));
        blocks.push_back(lti::sumblk("ua = u + wunc"));
        blocks.push_back(actuatorUncertaintyWeight("u", "zunc"));
        blocks.push_back(lti::sumblk("fsd = fs + wT"));
        blocks.push_back(unmodelledDynamicsWeight("fs", "zT"));
    } else {
        blocks.push_back(nominalActuator("u", "fs"));
    }
    blocks.push_back(std::move(carts));
    return lti::connect(blocks, generalizedPlantInputs(options), generalizedPlantOutputs(options));
}

}  // namespace avcosim::robust_problem
