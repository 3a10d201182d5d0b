#include "core/robust_problem/hinf_design.hpp"

#include "core/robust_problem/generalized_plant.hpp"

#include <chrono>
#include <stdexcept>

namespace avcosim::robust_problem {

lti::StateSpace namedForThePlant(lti::StateSpace K) {
    if (K.inputCount() != kMeasurements || K.outputCount() != kControls)
        throw std::invalid_argument("controller has " + std::to_string(K.inputCount()) + " inputs and " +
                                    std::to_string(K.outputCount()) + " outputs; the study's have 2 and 1");
    K.inputs = {"am2", "am3"};
    K.outputs = {"u"};
    return K;
}

HinfDesign designHinf(const lti::StateSpace& P, const robust::HinfOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    HinfDesign design;
    design.synthesis = robust::hinfSynthesis(P, kMeasurements, kControls, options);
    design.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    design.controller = namedForThePlant(design.synthesis.controller);
    return design;
}

}  // namespace avcosim::robust_problem
