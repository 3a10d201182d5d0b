#include "robust_problem/disturbance_loop.hpp"

#include "lti/interconnect.hpp"
#include "robust_problem/cart_model.hpp"
#include "robust_problem/study_weights.hpp"

namespace avcosim::robust_problem {

lti::StateSpace disturbanceLoop(const plant::Structure& structure, const std::optional<lti::StateSpace>& controller) {
    std::vector<lti::StateSpace> blocks{studyCartModel(structure), nominalActuator(), disturbanceColouring()};
    const std::vector<std::string> outputs{"xm2", "am2", "am3", "fs"};
    if (controller) {
        blocks.push_back(*controller);
        return lti::connect(blocks, {"dist"}, outputs);
    }
    return lti::selectSignals(lti::connect(blocks, {"dist", "u"}, outputs), outputs, {"dist"});
}

}  // namespace avcosim::robust_problem
