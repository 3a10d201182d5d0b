// The two controllers of the final comparison made for the adaptive-study plant, as units and
// with what they were made from:
//  - robust: the nominal wide-band H-infinity design (core/comparison_design), its controller file
//    for LtiController.fmu, and the spectral radius of its loop as co-simulated at 1/1600 s;
//  - adaptive: the RLS feedforward unit with the plant model's exact secondary (u -> am2) and
//    coupling (u -> am1) responses as its path models, so that the comparison measures the
//    algorithms, not an identification error.
#pragma once

#include "core/comparison_design/wideband_hinf_design.hpp"
#include "master/studies/common/control_cases.hpp"
#include "master/studies/comparison/compared_controllers.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace avcosim::master::comparison {

// Taps of the exact path responses: long enough to hold > 99.9 % of every path's energy (the paths
// ring for about 1850 taps), so no truncation error in the adaptive filter's models.
inline constexpr std::size_t kExactPathTaps = 2400;

struct RobustDesign {
    comparison_design::WidebandHinfDesign hinf;
    double sampledLoopRadius = 0.0;
    std::string controllerFile;  // folder/robust_controller.json
};

struct Contenders {
    RobustDesign design;
    PathEstimates paths;  // the RLS filter's secondary and coupling models
    ComparedController robust, adaptive;
};

// Designs both for the nominal adaptive_study structure and writes their files into folder
// (robust_controller.json, secondary_exact.json, coupling_exact.json); both controllers run from
// enableTime. Throws what the design and the file writers throw.
Contenders designContenders(const std::filesystem::path& folder, const comparison_design::WidebandWeights& weights,
                            double enableTime);

}  // namespace avcosim::master::comparison
