#include "tests/master/driven_plant.hpp"

namespace avcosim::master::testing {

SystemDescription drivenPlant(double stopTime) {
    SystemDescription system;
    system.name = "driven_plant";
    system.components = {{"disturbance", AVCOSIM_TEST_FMU_DIR "/DisturbanceSource.fmu", {}, {}},
                         {"plant", AVCOSIM_TEST_FMU_DIR "/ThreeCartPlant.fmu", {},
                          {{"structure", SsdType::String, "robust_study"}}}};
    system.connections = {{"disturbance", "d", "plant", "d"}};
    system.defaultExperiment = {0.0, stopTime};
    return system;
}

}  // namespace avcosim::master::testing
