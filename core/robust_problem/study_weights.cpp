#include "core/robust_problem/study_weights.hpp"

#include "core/lti/transfer_function.hpp"
#include "core/robust_problem/first_order_weight.hpp"

namespace avcosim::robust_problem {

lti::StateSpace nominalActuator(const char* input, const char* output) {
    return lti::tf({1.0}, {1.0 / 50.0, 1.0}, input, output);
}

lti::StateSpace unmodelledDynamicsWeight(const char* input, const char* output) {
    return lti::tf({2.1, 0.0}, {1.0, 40.0}, input, output);
}

lti::StateSpace actuatorUncertaintyWeight(const char* input, const char* output) {
    return firstOrderWeight(0.4, 2.0, 1.5, input, output);
}

lti::StateSpace controlWeight() { return lti::tf({15.0, 15.0 * 50.0}, {1.0, 500.0}, "u", "e1"); }

lti::StateSpace performanceWeight() { return lti::tf({1.0 / 0.28, 0.15 / 0.28}, {1.0, 16.0}, "am2", "e2"); }

lti::StateSpace accelerationWeight() { return lti::tf({1.0 / 70.0, 20.0 / 70.0}, {1.0, 0.15}, "am3", "e3"); }

lti::StateSpace disturbanceColouring() { return lti::tf({0.25}, {1.0, 0.25}, "dist", "ds"); }

}  // namespace avcosim::robust_problem
