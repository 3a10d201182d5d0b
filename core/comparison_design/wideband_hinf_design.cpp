#include "core/comparison_design/wideband_hinf_design.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"
#include "core/plant/linear_models.hpp"

#include <chrono>
#include <numbers>
#include <stdexcept>

namespace avcosim::comparison_design {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// plantModel names cart accelerations a1..an; an accelerometer reads the one of its cart.
std::string accelerationOf(const plant::Structure& structure, const std::string& accelerometer) {
    for (const auto& a : structure.accelerometers)
        if (a.name == accelerometer) return "a" + std::to_string(structure.cartIndex(a.cart) + 1);
    throw std::invalid_argument("wide-band H-infinity design: structure '" + structure.name +
                                "' has no accelerometer '" + accelerometer + "'");
}

void requirePositive(double value, const char* name) {
    if (!(value > 0.0)) throw std::invalid_argument(std::string("wide-band H-infinity design: ") + name +
                                                    " must be positive, got " + std::to_string(value));
}

lti::StateSpace gain(double k, const char* input, const char* output) {
    return lti::staticGain(Eigen::MatrixXd::Constant(1, 1, k), {input}, {output});
}

}  // namespace

lti::StateSpace widebandGeneralizedPlant(const plant::Structure& structure, const WidebandWeights& w) {
    for (const auto& [value, name] :
         {std::pair{w.disturbanceGain, "disturbanceGain"}, {w.disturbancePole, "disturbancePole"},
          {w.noiseScale, "noiseScale"}, {w.performanceGain, "performanceGain"},
          {w.performanceBandHz, "performanceBandHz"}, {w.am1Gain, "am1Gain"}, {w.controlGainLow, "controlGainLow"},
          {w.controlGainHigh, "controlGainHigh"}, {w.controlCornerHz, "controlCornerHz"}, {w.loopDelay, "loopDelay"}})
        requirePositive(value, name);

    lti::StateSpace carts = lti::selectSignals(plant::plantModel(structure),
                                               {accelerationOf(structure, "am1"), accelerationOf(structure, "am2")},
                                               {"u", "d"});
    carts.inputs = {"ua", "d"};
    carts.outputs = {"am1", "am2"};
    const double wb = kTwoPi * w.performanceBandHz, wc = kTwoPi * w.controlCornerHz, half = 0.5 * w.loopDelay;
    const std::vector<lti::StateSpace> blocks{
        std::move(carts),
        lti::tf({-half, 1.0}, {half, 1.0}, "u", "ua"),
        lti::tf({w.disturbanceGain}, {1.0, w.disturbancePole}, "dist", "d"),
        lti::tf({w.performanceGain * wb}, {1.0, wb}, "am2", "e2"),
        lti::tf({w.controlGainHigh, w.controlGainLow * wc}, {1.0, wc}, "u", "e1"),
        gain(w.am1Gain, "am1", "e3"),
        gain(w.noiseScale, "n1", "nu1"),
        gain(w.noiseScale, "n2", "nu2"),
        lti::sumblk("m1 = am1 + nu1"),
        lti::sumblk("m2 = am2 + nu2"),
    };
    return lti::connect(blocks, {"dist", "n1", "n2", "u"}, {"e1", "e2", "e3", "m1", "m2"});
}

WidebandHinfDesign designWidebandHinf(const plant::Structure& structure, const WidebandWeights& weights,
                                      const robust::HinfOptions& options) {
    const lti::StateSpace P = widebandGeneralizedPlant(structure, weights);
    const auto start = std::chrono::steady_clock::now();
    WidebandHinfDesign design;
    design.synthesis = robust::hinfSynthesis(P, kMeasurements, kControls, options);
    design.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    design.controller = design.synthesis.controller;
    design.controller.inputs = {"am1", "am2"};
    design.controller.outputs = {"u"};
    return design;
}

}  // namespace avcosim::comparison_design
