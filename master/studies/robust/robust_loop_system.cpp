#include "master/studies/robust/robust_loop_system.hpp"

#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/plant_controller_loop.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/studies/common/unit_settings.hpp"
#include "master/system/ssd_writer.hpp"

namespace avcosim::master {

namespace {

// Steps the delay buffer must span at the finest step the study uses (h = 0.01 s), with margin.
constexpr int kDelayBufferSteps = 16;
// Wdist = 0.25 / (s + 0.25), as Annex A colours the disturbance.
constexpr double kColouringGain = 0.25, kColouringPole = 0.25;

}  // namespace

SystemDescription robustLoopSystem(const RobustLoopRun& run) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    SystemDescription system;
    system.name = "robust_loop";

    system.components.push_back(disturbanceUnit(
        ColouredNoiseDisturbance{.seed = run.seed, .filterGain = kColouringGain, .filterPole = kColouringPole}));

    const ThreeCartPlantSettings plant{.structure = "robust_study",
                                       .actuatorGain = run.plant.actuatorGain,
                                       .actuatorPole = run.plant.actuatorPole,
                                       .inputDelay = run.plant.inputDelay,
                                       .delayBufferLength = kDelayBufferSteps,
                                       .springStiffness = run.plant.stiffness,
                                       .springDamping = run.plant.damping};
    system.components.push_back({"plant",
                                 packedFmu("ThreeCartPlant").string(),
                                 {{"u", C::Input, real}, {"d", C::Input, real}, {"am2", C::Output, real},
                                  {"am3", C::Output, real}, {"x2", C::Output, real}, {"fs", C::Output, real}},
                                 parameterBindings(plant)});

    const LtiControllerSettings controller{
        .controllerFile = run.controllerFile ? run.controllerFile->string() : std::string(),
        .enableTime = run.controllerEnabled ? 0.0 : disabledEnableTime(run.stopTime)};
    system.components.push_back({"controller",
                                 packedFmu(run.controllerUnit).string(),
                                 {{"y1", C::Input, real}, {"y2", C::Input, real}, {"u1", C::Output, real}},
                                 parameterBindings(controller)});

    system.connections = plantControllerConnections();
    system.defaultExperiment = {0.0, run.stopTime};
    return system;
}

void writeRobustLoopSystem(const RobustLoopRun& run, const std::filesystem::path& ssdFile) {
    writeSystemDescription(robustLoopSystem(run), ssdFile);
}

}  // namespace avcosim::master
