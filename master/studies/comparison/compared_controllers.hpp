// The two controllers of the final comparison as co-simulation units, wired the same way: both
// read the accelerometers am1 (cart 1, where the disturbance acts) and am2 (the residual) and
// drive the actuator command u of the plant.
//  - robust: the H-infinity design for this plant in LtiController.fmu (continuous, run exactly
//    over each step with its measurements held);
//  - adaptive: RLS feedforward with feedback-coupling compensation in RlsFeedforwardController.fmu,
//    the adaptive study's settings for that controller.
#pragma once

#include "master/studies/common/control_cases.hpp"
#include "master/system/system_description.hpp"

#include <string>
#include <utility>
#include <vector>

namespace avcosim::master::comparison {

struct ComparedController {
    std::string key;    // "robust", "adaptive"
    std::string title;
    SsdComponent unit;  // named "controller"
    std::vector<std::pair<std::string, std::string>> measurements;  // plant output -> controller input
    std::string output;  // the controller output that drives plant.u
};

ComparedController robustController(const std::string& controllerFile, double enableTime);

// The adaptive study's RLS case (order, forgetting factor, initial inverse covariance, coupling
// compensation on).
const ControlCase& rlsCase();
ComparedController adaptiveController(const std::string& secondaryFile, const std::string& couplingFile,
                                      double enableTime);

}  // namespace avcosim::master::comparison
