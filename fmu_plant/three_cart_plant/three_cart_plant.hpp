// The ThreeCartPlant co-simulation unit: the structure of a URDF file, an actuator with optional
// input delay, accelerometers with seeded noise, integrated exactly (ZOH map) or by CVODE.
#pragma once

#include "fmi/unit.hpp"
#include "core/plant/plant_dynamics.hpp"
#include "core/plant/structure.hpp"
#include "core/signal/gaussian_noise.hpp"
#include "fmu_plant/three_cart_plant/input_delay.hpp"
#include "fmu_plant/three_cart_plant/plant_stepper.hpp"
#include "fmu_plant/three_cart_plant/structure_overrides.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace avcosim::plant {

class ThreeCartPlant final : public fmi::Unit {
public:
    static constexpr std::size_t kCarts = 3;

    void declare(fmi::Registry& registry) override;
    void initialize(const fmi::Context& context, double startTime) override;
    void computeOutputs() override;
    void doStep(double t, double h) override;
    void saveState(fmi::StateWriter& out) const override;
    void loadState(fmi::StateReader& in) override;

    // Which stepper initialize() chose: "exact" or "cvode".
    const std::string& activeIntegrator() const { return activeIntegrator_; }
    // CVODE's relative tolerance: the fmi2SetupExperiment tolerance when defined, else relTol.
    double activeRelTol() const { return activeRelTol_; }

private:
    std::filesystem::path structureFile(const fmi::Context& context) const;
    void chooseStepper(const fmi::Context& context);
    void bindAccelerometers();
    void drawSensorNoise();

    // Inputs.
    double u_ = 0.0;
    double d_ = 0.0;
    // Outputs.
    std::array<double, kCarts> x_{}, v_{}, a_{}, am_{};
    double fs_ = 0.0;
    // Parameters (start values = defaults).
    std::string structure_ = "robust_study";
    StructureOverrides overrides_;
    double inputDelay_ = 0.0;
    int delayBufferLength_ = 4096;
    double sensorNoiseStd_ = 0.0;
    int noiseSeed_ = 1;
    std::string integrator_ = "auto";
    double relTol_ = 1e-8;
    double absTol_ = 1e-12;

    // Built by initialize().
    Structure model_;
    std::optional<PlantDynamics> dynamics_;
    std::unique_ptr<PlantStepper> stepper_;
    std::string activeIntegrator_;
    double activeRelTol_ = 0.0;
    std::optional<InputDelay> delay_;
    std::optional<signal::GaussianNoise> noise_;
    std::array<std::size_t, kCarts> sensorCart_{};
    std::array<double, kCarts> sensorNoise_{};
    std::array<double, 2 * kCarts + 1> state_{};
};

}  // namespace avcosim::plant
