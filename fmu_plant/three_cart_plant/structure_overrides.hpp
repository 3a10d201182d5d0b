// Parameter overrides of a structure file's values. Every overridable quantity is strictly
// positive physically, so 0 means "keep the file's value"; a negative or non-finite value is an
// error. Per-spring values win over the values for all springs.
#pragma once

#include "core/plant/structure.hpp"

#include <array>

namespace avcosim::plant {

struct StructureOverrides {
    std::array<double, 3> masses{};           // m1..m3, kg
    double stiffness = 0.0;                   // k, N/m, every spring
    double damping = 0.0;                     // b, N.s/m, every spring
    std::array<double, 4> springStiffness{};  // k1..k4, N/m, spring i of the file
    std::array<double, 4> springDamping{};    // b1..b4, N.s/m
    double actuatorGain = 0.0;                // 1/s
    double actuatorPole = 0.0;                // 1/s
};

// Throws std::invalid_argument naming the parameter: negative or non-finite, or set for a cart or
// spring the structure does not have.
void applyOverrides(const StructureOverrides& overrides, Structure& structure);

}  // namespace avcosim::plant
