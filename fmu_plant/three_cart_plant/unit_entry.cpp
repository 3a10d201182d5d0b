// The ThreeCartPlant's static facts and factory, called by the FMI export layer.
#include "fmu_plant/three_cart_plant/three_cart_plant.hpp"

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    avcosim::fmi::UnitInfo info;
    info.modelName = "ThreeCartPlant";
    info.modelIdentifier = "ThreeCartPlant";
    info.guid = "{050330d0-7d4a-47c5-bb66-71ca0f3cc034}";
    info.description = "Three carts between two walls joined by springs and dampers (structure from a URDF file), "
                       "an actuator force on one cart, a disturbance force on another, accelerometers with noise";
    info.logCategories = {"logEvents", "logStatusError"};
    info.units = {{"m", 0, 1},           {"m/s", 0, 1, -1}, {"m/s2", 0, 1, -2},  {"N", 1, 1, -2}, {"s", 0, 0, 1},
                  {"N/m", 1, 0, -2},     {"N.s/m", 1, 0, -1}, {"kg", 1},          {"1/s", 0, 0, -1}};
    info.defaultExperiment = {0.0, 10.0, 1e-2, 0.0};
    return info;
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() { return std::make_unique<avcosim::plant::ThreeCartPlant>(); }
