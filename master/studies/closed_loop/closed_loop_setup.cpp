#include "master/studies/closed_loop/closed_loop_setup.hpp"

#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/plant_controller_loop.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/studies/common/unit_settings.hpp"
#include "master/system/ssd_writer.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/lqg.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"

namespace avcosim::master {

namespace {

// LQG weights: x2 is what the study rejects; the control weight sets how hard the actuator
// works; the noise intensities say the filter trusts the accelerometers (study: measured am2, am3).
// Jacobi adds one step of delay around the loop: with x2 weights of 1e3 and 1e4 that delay made
// the loop diverge at h = 0.02 s, so the weight stays at 1e2 (about 10.7 dB on x2).
constexpr double kX2Weight = 1e2;
constexpr double kControlWeight = 1e-2;
constexpr double kDisturbanceIntensity = 1.0;
constexpr double kMeasurementNoiseIntensity = 1e-4;

// Wdist = 0.25 / (s + 0.25) on unit white noise, as the robust study colours its disturbance.
constexpr double kColouringGain = 0.25;
constexpr double kColouringPole = 0.25;

Eigen::Index outputIndex(const lti::StateSpace& sys, const std::string& name) {
    for (std::size_t i = 0; i < sys.outputs.size(); ++i)
        if (sys.outputs[i] == name) return static_cast<Eigen::Index>(i);
    throw std::invalid_argument("plant model has no output '" + name + "'");
}

}  // namespace

ClosedLoopDesign designClosedLoop(const std::filesystem::path& structureFile, const std::filesystem::path& folder) {
    ClosedLoopDesign design;
    design.plant = plant::plantModel(plant::loadStructure(structureFile));
    const Eigen::Index x2 = outputIndex(design.plant, "x2");
    lti::LqgWeights weights;
    weights.state = kX2Weight * design.plant.C.row(x2).transpose() * design.plant.C.row(x2);
    weights.control = Eigen::MatrixXd::Constant(1, 1, kControlWeight);
    weights.disturbance = Eigen::MatrixXd::Constant(1, 1, kDisturbanceIntensity);
    weights.noise = kMeasurementNoiseIntensity * Eigen::MatrixXd::Identity(2, 2);
    design.controller = lti::lqgController(design.plant, {"a2", "a3"}, {"u"}, {"d"}, weights);

    lti::StateSpace unitController = design.controller;
    unitController.inputs = {"y1", "y2"};
    unitController.outputs = {"u1"};
    design.controllerFile = std::filesystem::absolute(folder / "controller.json");
    lti::writeStateSpaceJson(unitController, design.controllerFile);
    return design;
}

SystemDescription closedLoopSystem(const ClosedLoopDesign& design, const ClosedLoopRun& run) {
    using C = ConnectorKind;
    SystemDescription system;
    system.name = run.controllerEnabled ? "closed_loop" : "open_loop";
    const auto real = SsdType::Real;
    system.components.push_back(disturbanceUnit(
        ColouredNoiseDisturbance{.seed = run.seed, .filterGain = kColouringGain, .filterPole = kColouringPole}));
    // The monolithic solution has no sensor noise: neither may the plant.
    const ThreeCartPlantSettings plant{.structure = "robust_study", .sensorNoiseStd = 0.0};
    system.components.push_back({"plant",
                                 packedFmu("ThreeCartPlant").string(),
                                 {{"u", C::Input, real}, {"d", C::Input, real}, {"am2", C::Output, real},
                                  {"am3", C::Output, real}, {"x2", C::Output, real}},
                                 parameterBindings(plant)});
    const LtiControllerSettings controller{
        .controllerFile = design.controllerFile.string(),
        .enableTime = run.controllerEnabled ? 0.0 : disabledEnableTime(run.stopTime)};
    system.components.push_back({"controller",
                                 packedFmu("LtiController").string(),
                                 {{"y1", C::Input, real}, {"y2", C::Input, real}, {"u1", C::Output, real}},
                                 parameterBindings(controller)});
    system.connections = plantControllerConnections();
    system.defaultExperiment = {0.0, run.stopTime};
    return system;
}

void writeClosedLoopSystem(const ClosedLoopDesign& design, const ClosedLoopRun& run,
                           const std::filesystem::path& ssdFile) {
    writeSystemDescription(closedLoopSystem(design, run), ssdFile);
}

std::vector<double> monolithicX2(const ClosedLoopDesign& design, bool closedLoop, std::span<const double> d,
                                 double h) {
    const lti::StateSpace loop = closedLoop ? lti::connect({design.plant, design.controller}, {"d"}, {"x2"})
                                            : lti::selectSignals(design.plant, {"x2"}, {"d"});
    const lti::StateSpace discrete = lti::discretizeZoh(loop, h);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(discrete.states());
    std::vector<double> x2(d.size());
    for (std::size_t n = 0; n < d.size(); ++n) {
        x2[n] = (discrete.C * x)(0) + discrete.D(0, 0) * d[n];
        x = discrete.A * x + discrete.B.col(0) * d[n];
    }
    return x2;
}

}  // namespace avcosim::master
