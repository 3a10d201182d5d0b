// The closed loop of issue 2: coloured-noise disturbance -> robust-study plant <-> LQG
// controller, as an SSP system of the packed units, and the same loop solved in one piece
// (monolithic) for comparison.
#pragma once

#include "core/lti/state_space.hpp"
#include "master/system/system_description.hpp"

#include <filesystem>
#include <span>
#include <vector>

namespace avcosim::master {

struct ClosedLoopDesign {
    lti::StateSpace plant;       // plantModel(structure file): inputs u, d
    lti::StateSpace controller;  // continuous LQG: inputs a2, a3 (measurements), output u
    std::filesystem::path controllerFile;  // the LQG as the LtiController reads it (y1, y2 -> u1)
};

// Designs the LQG on the plant of structureFile (the robust study's robust_study.urdf; state
// weight on x2) and writes it to folder/controller.json. Throws when the design or the file fails.
ClosedLoopDesign designClosedLoop(const std::filesystem::path& structureFile, const std::filesystem::path& folder);

struct ClosedLoopRun {
    bool controllerEnabled = true;  // false: the controller outputs 0 for the whole run
    double stopTime = 100.0;
    std::uint64_t seed = 1;         // of the disturbance's white noise
};

// The system of the three packed units (absolute sources from fmuDirectory()).
SystemDescription closedLoopSystem(const ClosedLoopDesign& design, const ClosedLoopRun& run);

// closedLoopSystem written as an .ssd. Throws SsdError when the file cannot be written.
void writeClosedLoopSystem(const ClosedLoopDesign& design, const ClosedLoopRun& run,
                           const std::filesystem::path& ssdFile);

// Names of the columns the studies and tests read from the run's record.
inline constexpr const char* kDisturbanceColumn = "disturbance.d";
inline constexpr const char* kX2Column = "plant.x2";
inline constexpr const char* kForceColumn = "plant.fs";

// x2 of the monolithic solution at every communication point: the plant and (when closed)
// the controller joined with core/lti, discretised exactly at h, driven by d held constant
// over each step (d[n] over [t_n, t_n + h], as the co-simulation hands it to the plant).
std::vector<double> monolithicX2(const ClosedLoopDesign& design, bool closedLoop, std::span<const double> d,
                                 double h);

}  // namespace avcosim::master
