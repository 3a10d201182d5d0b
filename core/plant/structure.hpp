// A one-dimensional chain of carts, springs and dampers, with one actuator and one disturbance
// input: the physical description a URDF file with an avcosim:structure element gives.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace avcosim::plant {

struct Cart {
    std::string name;
    double mass = 0.0;  // kg, > 0
};

// Force on `from` (and the opposite on `to`): k e + cubic e^3 + b de/dt, with the elongation
// e = x_to - x_from. The ground (the URDF root link) does not move.
struct Spring {
    std::string from, to;
    double stiffness = 0.0;       // N/m
    double damping = 0.0;         // N.s/m
    double cubicStiffness = 0.0;  // N/m^3; non-zero makes the structure nonlinear
};

// Force fs from the command u through gain / (s + pole), optionally clipped to +-saturation.
struct Actuator {
    std::string cart;
    double gain = 0.0;  // 1/s
    double pole = 0.0;  // 1/s, > 0
    double saturation = std::numeric_limits<double>::infinity();  // N; infinite: linear
};

struct Accelerometer {
    std::string name;
    std::string cart;
};

struct Structure {
    std::string name;
    std::string ground;
    std::vector<Cart> carts;  // in the order of the URDF's links: states x1, x2, ... follow it
    std::vector<Spring> springs;
    Actuator actuator;
    std::string disturbanceCart;
    std::vector<Accelerometer> accelerometers;

    // Index of the cart with that name; throws std::invalid_argument listing the carts otherwise.
    std::size_t cartIndex(std::string_view cartName) const;
    // No cubic spring term and no actuator saturation: the model is exactly LTI.
    bool isLinear() const;
    // Throws std::invalid_argument naming the first bad value (non-positive mass or pole,
    // negative stiffness/damping/gain/saturation, unknown cart name, spring from a cart to itself).
    void validate() const;
};

}  // namespace avcosim::plant
