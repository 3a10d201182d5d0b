#include "fmu_plant/three_cart_plant/three_cart_plant.hpp"

#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"
#include "fmu_plant/three_cart_plant/cvode_stepper.hpp"
#include "fmu_plant/three_cart_plant/zoh_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace avcosim::plant {

using fmi::Causality;
using fmi::Variability;

namespace {

fmi::VariableSpec parameter(std::string name, std::string unit, std::string description) {
    return {.name = std::move(name), .causality = Causality::parameter, .variability = Variability::fixed,
            .initial = fmi::Initial::exact, .unit = std::move(unit), .description = std::move(description)};
}

fmi::VariableSpec output(std::string name, std::string unit, std::string description, std::vector<std::string> dependsOn = {}) {
    return {.name = std::move(name), .causality = Causality::output, .unit = std::move(unit),
            .description = std::move(description), .dependsOn = std::move(dependsOn)};
}

const char* const kOverrideNote = " (0: the structure file's value)";

}  // namespace

void ThreeCartPlant::declare(fmi::Registry& r) {
    r.real(u_, {.name = "u", .causality = Causality::input, .unit = "N",
                .description = "actuator command; the actuator turns it into the force fs through "
                               "actuatorGain/(s + actuatorPole)"});
    r.real(d_, {.name = "d", .causality = Causality::input, .unit = "N",
                .description = "disturbance force on the structure's disturbance cart"});
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto n = std::to_string(i + 1);
        r.real(x_[i], output("x" + n, "m", "displacement of cart " + n));
    }
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto n = std::to_string(i + 1);
        r.real(v_[i], output("v" + n, "m/s", "velocity of cart " + n));
    }
    // The disturbance force accelerates its cart at once; the actuator force is a state, so u
    // never reaches an output directly. d is declared for every cart: the structure file chooses
    // the disturbance cart after the description is fixed.
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto n = std::to_string(i + 1);
        r.real(a_[i], output("a" + n, "m/s2", "acceleration of cart " + n, {"d"}));
    }
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto n = std::to_string(i + 1);
        r.real(am_[i], output("am" + n, "m/s2", "accelerometer am" + n + ": acceleration of its cart plus sensor noise", {"d"}));
    }
    r.real(fs_, output("fs", "N", "actuator force on the actuator's cart"));

    r.string(structure_, parameter("structure", "",
                                   "robust_study or adaptive_study (shipped in resources/), or a URDF file: relative to "
                                   "resources/, an absolute path or a file: URI"));
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto n = std::to_string(i + 1);
        r.real(overrides_.masses[i], parameter("m" + n, "kg", "mass of cart " + n + kOverrideNote));
    }
    r.real(overrides_.stiffness, parameter("k", "N/m", std::string("stiffness of every spring") + kOverrideNote));
    r.real(overrides_.damping, parameter("b", "N.s/m", std::string("damping of every spring") + kOverrideNote));
    for (std::size_t i = 0; i < overrides_.springStiffness.size(); ++i) {
        const auto n = std::to_string(i + 1);
        r.real(overrides_.springStiffness[i],
               parameter("k" + n, "N/m", "stiffness of spring " + n + " of the structure file, over k" + kOverrideNote));
    }
    for (std::size_t i = 0; i < overrides_.springDamping.size(); ++i) {
        const auto n = std::to_string(i + 1);
        r.real(overrides_.springDamping[i],
               parameter("b" + n, "N.s/m", "damping of spring " + n + " of the structure file, over b" + kOverrideNote));
    }
    r.real(overrides_.actuatorGain, parameter("actuatorGain", "1/s", std::string("actuator gain") + kOverrideNote));
    r.real(overrides_.actuatorPole, parameter("actuatorPole", "1/s", std::string("actuator pole") + kOverrideNote));
    r.real(inputDelay_, parameter("inputDelay", "s",
                                  "transport delay on u; a multiple of the communication step delays by exactly that many steps"));
    r.integer(delayBufferLength_, parameter("delayBufferLength", "", "how many steps the delay buffer can span (inputDelay / step)"));
    r.real(sensorNoiseStd_, parameter("sensorNoiseStd", "m/s2", "standard deviation of each accelerometer's white noise"));
    r.integer(noiseSeed_, parameter("noiseSeed", "", "seed of the sensor noise"));
    r.string(integrator_, parameter("integrator", "",
                                    "exact (zero-order-hold map, linear structures), cvode, or auto: exact when the "
                                    "structure is linear, cvode otherwise"));
    r.real(relTol_, parameter("relTol", "", "CVODE relative tolerance, unless fmi2SetupExperiment defines a tolerance, "
                                            "which is then used instead"));
    r.real(absTol_, parameter("absTol", "", "CVODE absolute tolerance"));
}

std::filesystem::path ThreeCartPlant::structureFile(const fmi::Context& context) const {
    for (const auto* shipped : {"robust_study", "adaptive_study"})
        if (structure_ == shipped) return context.resourceFile(structure_ + ".urdf");
    return context.resourceFile(structure_);
}

void ThreeCartPlant::initialize(const fmi::Context& context, double) {
    try {
        model_ = loadStructure(structureFile(context));
        applyOverrides(overrides_, model_);
        if (model_.carts.size() != kCarts)
            throw fmi::UnitError("structure '" + structure_ + "' has " + std::to_string(model_.carts.size()) +
                                 " carts; this unit models exactly " + std::to_string(kCarts));
        bindAccelerometers();
        dynamics_.emplace(model_);
        chooseStepper(context);
        // 2^20 steps: a delay of 1 s at a microsecond step, 16 MB of samples.
        constexpr int maxDelaySteps = 1 << 20;
        if (delayBufferLength_ < 1 || delayBufferLength_ > maxDelaySteps)
            throw fmi::UnitError("delayBufferLength must be between 1 and " + std::to_string(maxDelaySteps) + ", not " +
                                 std::to_string(delayBufferLength_));
        delay_.emplace(inputDelay_, static_cast<std::size_t>(delayBufferLength_));
        noise_.emplace(sensorNoiseStd_, static_cast<std::uint64_t>(static_cast<std::uint32_t>(noiseSeed_)));
    } catch (const fmi::UnitError&) {
        throw;
    } catch (const std::exception& e) {
        throw fmi::UnitError(e.what());
    }
    state_.fill(0.0);
    context.log("logEvents", "structure " + model_.name + ", integrator " + activeIntegrator_);
    drawSensorNoise();
    computeOutputs();
}

void ThreeCartPlant::bindAccelerometers() {
    for (std::size_t i = 0; i < kCarts; ++i) {
        const auto name = "am" + std::to_string(i + 1);
        const auto found = std::find_if(model_.accelerometers.begin(), model_.accelerometers.end(),
                                        [&](const Accelerometer& a) { return a.name == name; });
        if (found == model_.accelerometers.end())
            throw fmi::UnitError("structure '" + structure_ + "' declares no accelerometer named " + name);
        sensorCart_[i] = model_.cartIndex(found->cart);
    }
}

void ThreeCartPlant::chooseStepper(const fmi::Context& context) {
    const bool linear = model_.isLinear();
    if (integrator_ == "exact" && !linear)
        throw fmi::UnitError("integrator 'exact' needs a linear structure; this one has cubic springs or actuator "
                             "saturation: use cvode or auto");
    if (integrator_ == "exact" || (integrator_ == "auto" && linear)) {
        stepper_ = std::make_unique<ZohStepper>(plantModel(model_));
        activeIntegrator_ = "exact";
    } else if (integrator_ == "cvode" || integrator_ == "auto") {
        // The importer's tolerance, when it defines one, is what the whole simulation asked for.
        const std::optional<double> requested = context.tolerance();
        activeRelTol_ = requested.value_or(relTol_);
        stepper_ = std::make_unique<CvodeStepper>(*dynamics_, activeRelTol_, absTol_);
        activeIntegrator_ = "cvode";
        context.log("logEvents", "CVODE relTol " + std::to_string(activeRelTol_) +
                                     (requested ? " (fmi2SetupExperiment tolerance)" : " (parameter relTol)"));
    } else {
        throw fmi::UnitError("integrator '" + integrator_ + "' is not one of exact, cvode, auto");
    }
}

void ThreeCartPlant::drawSensorNoise() {
    for (auto& n : sensorNoise_) n = noise_->next();
}

void ThreeCartPlant::computeOutputs() {
    std::copy_n(state_.begin(), kCarts, x_.begin());
    std::copy_n(state_.begin() + kCarts, kCarts, v_.begin());
    dynamics_->accelerations(state_, d_, a_);
    for (std::size_t i = 0; i < kCarts; ++i) am_[i] = a_[sensorCart_[i]] + sensorNoise_[i];
    fs_ = dynamics_->actuatorForce(state_);
}

void ThreeCartPlant::doStep(double t, double h) {
    try {
        stepper_->step(t, h, delay_->apply(t, u_), d_, state_);
    } catch (const std::exception& e) {
        throw fmi::UnitError("step from t = " + std::to_string(t) + " s: " + e.what());
    }
    if (!std::all_of(state_.begin(), state_.end(), [](double s) { return std::isfinite(s); }))
        throw fmi::UnitError("the plant state is not finite after the step from t = " + std::to_string(t) +
                             " s (the integration diverged)");
    drawSensorNoise();
    computeOutputs();
}

void ThreeCartPlant::saveState(fmi::StateWriter& out) const {
    out.doubles({state_.begin(), state_.end()});
    out.doubles({sensorNoise_.begin(), sensorNoise_.end()});
    out.doubles(delay_->samples());
    out.text(noise_->saveState());
}

void ThreeCartPlant::loadState(fmi::StateReader& in) {
    std::vector<double> state, sensorNoise, delaySamples;
    std::string noise;
    in.doubles(state);
    in.doubles(sensorNoise);
    in.doubles(delaySamples);
    in.text(noise);
    if (state.size() != state_.size() || sensorNoise.size() != sensorNoise_.size())
        throw fmi::UnitError("FMU state was not saved by a ThreeCartPlant");
    try {
        delay_->restore(delaySamples);
        noise_->loadState(noise);
    } catch (const std::exception& e) {
        throw fmi::UnitError(std::string("FMU state cannot be restored: ") + e.what());
    }
    std::copy(state.begin(), state.end(), state_.begin());
    std::copy(sensorNoise.begin(), sensorNoise.end(), sensorNoise_.begin());
    computeOutputs();
}

}  // namespace avcosim::plant
