// The DisturbanceSource's static facts and factory, called by the FMI export layer.
#include "fmu_plant/disturbance_source/disturbance_source.hpp"

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    avcosim::fmi::UnitInfo info;
    info.modelName = "DisturbanceSource";
    info.modelIdentifier = "DisturbanceSource";
    info.guid = "{75118cf1-209f-44ab-86fa-b68cc377959a}";
    info.description = "Disturbance force: coloured noise (white noise through gain/(s + pole), exact per step), "
                       "white noise, multisine, step or impulse; seeded and reproducible";
    info.logCategories = {"logEvents", "logStatusError"};
    info.units = {{"N", 1, 1, -2}, {"s", 0, 0, 1}, {"1/s", 0, 0, -1}, {"N2.s", 2, 2, -3}};
    info.defaultExperiment = {0.0, 10.0, 1e-2, 0.0};
    info.needsResources = false;  // reads no file
    return info;
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() { return std::make_unique<avcosim::plant::DisturbanceSource>(); }
