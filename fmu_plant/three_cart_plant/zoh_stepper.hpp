// Exact zero-order-hold map x <- Ad x + Bd [u; d] of the linear plant: exact to rounding for
// inputs held over the step, and about 500 times cheaper than a numerical integrator.
#pragma once

#include "core/lti/state_space.hpp"
#include "fmu_plant/three_cart_plant/plant_stepper.hpp"

#include <Eigen/Dense>

namespace avcosim::plant {

class ZohStepper final : public PlantStepper {
public:
    static constexpr int kStates = 7;
    static constexpr int kInputs = 2;

    // plant: the continuous plantModel() of a three-cart structure (7 states, inputs u, d).
    // Throws std::invalid_argument for another shape or a discrete system.
    explicit ZohStepper(const lti::StateSpace& plant);

    // Ad and Bd are recomputed only when h differs from the previous step; fixed-size matrices
    // keep even that free of heap allocation.
    void step(double t, double h, double u, double d, std::span<double> state) override;

private:
    using Augmented = Eigen::Matrix<double, kStates + kInputs, kStates + kInputs>;
    Eigen::Matrix<double, kStates, kStates> a_;
    Eigen::Matrix<double, kStates, kInputs> b_;
    Eigen::Matrix<double, kStates, kStates> ad_;
    Eigen::Matrix<double, kStates, kInputs> bd_;
    double cachedStep_ = 0.0;
};

}  // namespace avcosim::plant
