#include "robust_loop_system.hpp"

#include "studies/fmu_locator.hpp"
#include "studies/plant_controller_loop.hpp"
#include "system/ssd_writer.hpp"


namespace avcosim::master {

namespace {

// Steps the delay buffer must span at the finest step the study uses (h = 0.01 s), with margin.
constexpr int kDelayBufferSteps = 16;

}  // namespace

void writeRobustLoopSystem(const RobustLoopRun& run, const std::filesystem::path& ssdFile) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    SystemDescription system;
    system.name = "robust_loop";

    system.components.push_back({"disturbance",
                                 packedFmu("DisturbanceSource").string(),
                                 {{"d", C::Output, real}},
                                 {{"kind", SsdType::String, "coloured_noise"},
                                  {"seed", SsdType::Integer, std::to_string(run.seed)},
                                  {"filterGain", real, "0.25"},   // Wdist = 0.25 / (s + 0.25)
                                  {"filterPole", real, "0.25"}}});

    std::vector<SsdParameter> plant{{"structure", SsdType::String, "robust_study"},
                                    {"actuatorGain", real, parameterText(run.plant.actuatorGain)},
                                    {"actuatorPole", real, parameterText(run.plant.actuatorPole)},
                                    {"inputDelay", real, parameterText(run.plant.inputDelay)},
                                    {"delayBufferLength", SsdType::Integer, std::to_string(kDelayBufferSteps)}};
    for (std::size_t i = 0; i < run.plant.stiffness.size(); ++i)
        plant.push_back({"k" + std::to_string(i + 1), real, parameterText(run.plant.stiffness[i])});
    for (std::size_t i = 0; i < run.plant.damping.size(); ++i)
        plant.push_back({"b" + std::to_string(i + 1), real, parameterText(run.plant.damping[i])});
    system.components.push_back({"plant",
                                 packedFmu("ThreeCartPlant").string(),
                                 {{"u", C::Input, real}, {"d", C::Input, real}, {"am2", C::Output, real},
                                  {"am3", C::Output, real}, {"x2", C::Output, real}, {"fs", C::Output, real}},
                                 std::move(plant)});

    std::vector<SsdParameter> controller{
        {"enableTime", real, parameterText(run.controllerEnabled ? 0.0 : disabledEnableTime(run.stopTime))}};
    if (run.controllerFile) controller.push_back({"controllerFile", SsdType::String, run.controllerFile->string()});
    system.components.push_back({"controller",
                                 packedFmu(run.controllerUnit).string(),
                                 {{"y1", C::Input, real}, {"y2", C::Input, real}, {"u1", C::Output, real}},
                                 std::move(controller)});

    system.connections = plantControllerConnections();
    system.defaultExperiment = {0.0, run.stopTime};
    writeSystemDescription(system, ssdFile);
}

}  // namespace avcosim::master
