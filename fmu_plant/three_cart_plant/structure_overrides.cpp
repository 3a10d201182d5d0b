#include "fmu_plant/three_cart_plant/structure_overrides.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::plant {

namespace {

// True when the parameter is set (> 0); throws for values that cannot be meant.
bool isSet(double value, const std::string& parameter) {
    if (!std::isfinite(value) || value < 0.0)
        throw std::invalid_argument("parameter " + parameter + " = " + std::to_string(value) +
                                    " is invalid: give a positive value, or 0 to keep the structure file's value");
    return value > 0.0;
}

void override(double value, const std::string& parameter, double& target) {
    if (isSet(value, parameter)) target = value;
}

// For per-element overrides beyond what the structure has (k4 for a three-spring file).
void requireElement(std::size_t index, std::size_t available, const std::string& parameter, const char* kind) {
    if (index >= available)
        throw std::invalid_argument("parameter " + parameter + " is set but the structure has only " +
                                    std::to_string(available) + " " + kind);
}

}  // namespace

void applyOverrides(const StructureOverrides& o, Structure& s) {
    for (std::size_t i = 0; i < o.masses.size(); ++i) {
        const auto name = "m" + std::to_string(i + 1);
        if (!isSet(o.masses[i], name)) continue;
        requireElement(i, s.carts.size(), name, "carts");
        s.carts[i].mass = o.masses[i];
    }
    for (auto& spring : s.springs) {
        override(o.stiffness, "k", spring.stiffness);
        override(o.damping, "b", spring.damping);
    }
    for (std::size_t i = 0; i < o.springStiffness.size(); ++i) {
        const auto index = std::to_string(i + 1);
        if (isSet(o.springStiffness[i], "k" + index)) {
            requireElement(i, s.springs.size(), "k" + index, "springs");
            s.springs[i].stiffness = o.springStiffness[i];
        }
        if (isSet(o.springDamping[i], "b" + index)) {
            requireElement(i, s.springs.size(), "b" + index, "springs");
            s.springs[i].damping = o.springDamping[i];
        }
    }
    override(o.actuatorGain, "actuatorGain", s.actuator.gain);
    override(o.actuatorPole, "actuatorPole", s.actuator.pole);
}

}  // namespace avcosim::plant
