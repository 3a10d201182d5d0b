#include "core/robust_problem/disturbance_loop.hpp"

#include "core/plant/linear_models.hpp"

#include "core/lti/interconnect.hpp"
#include "core/robust_problem/cart_model.hpp"
#include "core/robust_problem/study_weights.hpp"

namespace avcosim::robust_problem {

lti::StateSpace disturbanceLoop(const plant::Structure& structure, const std::optional<lti::StateSpace>& controller,
                                AccelerationModel accelerations) {
    std::vector<lti::StateSpace> blocks{studyCartModel(structure, accelerations), nominalActuator(), disturbanceColouring()};
    const std::vector<std::string> outputs{"xm2", "am2", "am3", "fs"};
    if (controller) {
        blocks.push_back(*controller);
        return lti::connect(blocks, {"dist"}, outputs);
    }
    return lti::selectSignals(lti::connect(blocks, {"dist", "u"}, outputs), outputs, {"dist"});
}

lti::StateSpace physicalDisturbanceLoop(const plant::Structure& structure, const lti::StateSpace& controller) {
    lti::StateSpace plant = plant::plantModel(structure);
    for (auto& name : plant.outputs) {
        if (name == "a2") name = "am2";
        if (name == "a3") name = "am3";
    }
    return lti::connect({plant, controller}, {"d"}, {"x2", "am2", "am3", "fs"});
}

}  // namespace avcosim::robust_problem
