#include "core/plant/plant_dynamics.hpp"

#include <algorithm>

namespace avcosim::plant {

PlantDynamics::PlantDynamics(const Structure& s)
    : actuatedCart_(0), disturbedCart_(0), gain_(s.actuator.gain), pole_(s.actuator.pole),
      saturation_(s.actuator.saturation) {
    s.validate();
    auto index = [&](const std::string& end) { return end == s.ground ? -1 : static_cast<int>(s.cartIndex(end)); };
    for (const auto& spring : s.springs)
        links_.push_back(Link{index(spring.from), index(spring.to), spring.stiffness, spring.damping, spring.cubicStiffness});
    for (const auto& cart : s.carts) inverseMasses_.push_back(1.0 / cart.mass);
    actuatedCart_ = s.cartIndex(s.actuator.cart);
    disturbedCart_ = s.cartIndex(s.disturbanceCart);
}

double PlantDynamics::actuatorForce(std::span<const double> state) const {
    return std::clamp(state[2 * carts()], -saturation_, saturation_);
}

void PlantDynamics::accelerations(std::span<const double> state, double d, std::span<double> acceleration) const {
    const std::size_t n = carts();
    auto position = [&](int cart) { return cart < 0 ? 0.0 : state[static_cast<std::size_t>(cart)]; };
    auto velocity = [&](int cart) { return cart < 0 ? 0.0 : state[n + static_cast<std::size_t>(cart)]; };
    std::fill(acceleration.begin(), acceleration.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
    // Forces first, then one division per cart (as a = F/m).
    for (const auto& link : links_) {
        const double e = position(link.to) - position(link.from);
        const double rate = velocity(link.to) - velocity(link.from);
        const double force = link.stiffness * e + link.cubicStiffness * e * e * e + link.damping * rate;
        if (link.from >= 0) acceleration[static_cast<std::size_t>(link.from)] += force;
        if (link.to >= 0) acceleration[static_cast<std::size_t>(link.to)] -= force;
    }
    acceleration[actuatedCart_] += actuatorForce(state);
    acceleration[disturbedCart_] += d;
    for (std::size_t i = 0; i < n; ++i) acceleration[i] *= inverseMasses_[i];
}

void PlantDynamics::derivative(std::span<const double> state, double u, double d, std::span<double> stateDerivative) const {
    const std::size_t n = carts();
    std::copy_n(state.begin() + static_cast<std::ptrdiff_t>(n), n, stateDerivative.begin());
    accelerations(state, d, stateDerivative.subspan(n, n));
    stateDerivative[2 * n] = gain_ * u - pole_ * state[2 * n];
}

}  // namespace avcosim::plant
