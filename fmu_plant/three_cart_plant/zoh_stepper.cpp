#include "fmu_plant/three_cart_plant/zoh_stepper.hpp"

#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace avcosim::plant {

ZohStepper::ZohStepper(const lti::StateSpace& plant) {
    plant.validate();
    if (plant.isDiscrete()) throw std::invalid_argument("ZOH stepper: the plant model must be continuous");
    if (plant.states() != kStates || plant.B.cols() != kInputs)
        throw std::invalid_argument("ZOH stepper: expected 7 states and 2 inputs (three carts and the actuator), got " +
                                    std::to_string(plant.states()) + " states and " + std::to_string(plant.B.cols()) +
                                    " inputs");
    a_ = plant.A;
    b_ = plant.B;
}

void ZohStepper::step(double, double h, double u, double d, std::span<double> state) {
    if (h != cachedStep_) {
        // Same construction as lti::discretizeZoh, in fixed-size storage: exp([A B; 0 0] h).
        Augmented augmented = Augmented::Zero();
        augmented.topLeftCorner<kStates, kStates>() = a_ * h;
        augmented.topRightCorner<kStates, kInputs>() = b_ * h;
        const Augmented e = augmented.exp();
        ad_ = e.topLeftCorner<kStates, kStates>();
        bd_ = e.topRightCorner<kStates, kInputs>();
        cachedStep_ = h;
    }
    Eigen::Map<Eigen::Matrix<double, kStates, 1>> x(state.data());
    const Eigen::Matrix<double, kStates, 1> next = ad_ * x + bd_ * Eigen::Vector2d(u, d);
    x = next;
}

}  // namespace avcosim::plant
