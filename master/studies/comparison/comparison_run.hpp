// One co-simulated run of the final comparison: ThreeCartPlant.fmu (adaptive_study structure,
// accelerometer noise), the disturbance unit and, closed loop, the controller unit, stepped by
// the master at 1600 Hz with Gauss-Seidel ordering, plant first: the command computed from the
// measurements at t_n is held over [t_n, t_n+1], as the adaptive study runs its loops. Open loop
// is the same system without the controller (u stays 0), with the same disturbance and sensor
// noise sequences, so that open and closed residuals differ by the control alone.
#pragma once

#include "master/studies/comparison/compared_controllers.hpp"
#include "master/studies/comparison/disturbance_cases.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master::comparison {

struct RunRecord {
    std::string csv;  // the master's record, relative to the study folder
    std::vector<double> time, am1, am2, fs, u, d;  // one value per communication point
    double secondsPerSample = 0.0;  // wall clock of the whole co-simulation (CSV writing included)
};

// Writes <tag>.ssd and <tag>.csv into folder (products: the record is kept in memory); controller
// nullptr: open loop. Throws when the run fails or the stepping order is not disturbance, plant,
// controller.
RunRecord runComparison(const std::filesystem::path& folder, const std::string& tag,
                        const DisturbanceCase& disturbance, const ComparedController* controller, double stopTime,
                        std::int64_t noiseSeed);

// The same on another plant unit named "plant" with connectors u, d, am1, am2 (a variation of the
// adaptive-study plant: study_systems.hpp plantUnit), which also sets the sensor noise.
RunRecord runComparison(const std::filesystem::path& folder, const std::string& tag,
                        const DisturbanceCase& disturbance, const ComparedController* controller, double stopTime,
                        const SsdComponent& plant);

}  // namespace avcosim::master::comparison
