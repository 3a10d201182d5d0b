// The central H-infinity suboptimal controller of a generalized plant at one level gamma
// (Glover-Doyle formulas, SLICOT SB10FD).
#pragma once

#include "core/lti/state_space.hpp"

#include <string>

namespace avcosim::robust {

// Signal counts of a generalized plant P: [w; u] -> [z; y], the controls u being the last
// inputs and the measurements y the last outputs.
struct PlantPartition {
    Eigen::Index disturbances = 0;  // w
    Eigen::Index controls = 0;      // u
    Eigen::Index errors = 0;        // z
    Eigen::Index measurements = 0;  // y
};

// Checks the counts against P (at least one of each signal, controls <= errors, measurements <=
// disturbances, at least one state) and throws std::invalid_argument saying what is wrong.
PlantPartition partitionPlant(const lti::StateSpace& P, int nMeasurements, int nControls);

struct CentralController {
    bool admissible = false;  // false: no admissible controller at this gamma
    std::string reason;       // why not, when not admissible
    lti::StateSpace controller;  // measurements -> controls, named after P's signals
    // Reciprocal condition numbers of the control and measurement transformations and of the
    // X and Y Riccati equations (SB10FD's RCOND).
    Eigen::Vector4d rcond = Eigen::Vector4d::Zero();
};

// Returns admissible = false when gamma is too small (SB10FD INFO 6, 7 or 8). Throws
// std::invalid_argument when an assumption of the formulas is violated (the rank conditions on
// D12, D21 and the j-omega-axis conditions), naming it, and SlicotError for other failures.
CentralController centralController(const lti::StateSpace& P, int nMeasurements, int nControls, double gamma);

}  // namespace avcosim::robust
