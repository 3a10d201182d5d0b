// The plant's equations of motion in their general (possibly nonlinear) form, evaluated without
// allocation: what a numerical integrator needs. State layout as plantModel():
// x1..xn, v1..vn, fa.
#pragma once

#include "core/plant/structure.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::plant {

class PlantDynamics {
public:
    // Throws std::invalid_argument if the structure does not validate.
    explicit PlantDynamics(const Structure& structure);

    std::size_t carts() const { return inverseMasses_.size(); }
    std::size_t states() const { return 2 * carts() + 1; }

    // state' for command u and disturbance force d.
    void derivative(std::span<const double> state, double u, double d, std::span<double> stateDerivative) const;
    // Cart accelerations (size carts()) at this state with disturbance force d.
    void accelerations(std::span<const double> state, double d, std::span<double> acceleration) const;
    // The force the actuator applies: fa, clipped at the saturation.
    double actuatorForce(std::span<const double> state) const;

private:
    struct Link {
        int from, to;  // cart indices, -1 for the ground
        double stiffness, damping, cubicStiffness;
    };
    std::vector<Link> links_;
    std::vector<double> inverseMasses_;
    std::size_t actuatedCart_, disturbedCart_;
    double gain_, pole_, saturation_;
};

}  // namespace avcosim::plant
