// The co-simulated loop of the robust study as an SSP system of packed units: coloured-noise
// DisturbanceSource -> ThreeCartPlant (structure robust_study, parameters of a realisation) <->
// a controller unit measuring am2, am3 and driving u.
#pragma once

#include "master/studies/robust/plant_realisation.hpp"
#include "master/system/system_description.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace avcosim::master {

struct RobustLoopRun {
    std::string controllerUnit;  // model identifier of the packed controller FMU
    std::optional<std::filesystem::path> controllerFile;  // empty: the unit's default resource
    bool controllerEnabled = true;  // false: open loop (enable time beyond the stop time)
    PlantRealisation plant;
    double stopTime = 100.0;
    std::uint64_t seed = 1;  // of the disturbance's white noise
};

// Columns of the run's record the study reads.
inline constexpr const char* kRobustX2 = "plant.x2";
inline constexpr const char* kRobustForce = "plant.fs";
inline constexpr const char* kRobustDisturbance = "disturbance.d";

SystemDescription robustLoopSystem(const RobustLoopRun& run);

// robustLoopSystem written as an .ssd. Throws SsdError when the file cannot be written.
void writeRobustLoopSystem(const RobustLoopRun& run, const std::filesystem::path& ssdFile);

}  // namespace avcosim::master
