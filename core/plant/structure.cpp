#include "core/plant/structure.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::plant {

namespace {

void require(bool condition, const std::string& message) {
    if (!condition) throw std::invalid_argument("structure: " + message);
}

void requireNonNegative(double value, const std::string& what) {
    require(std::isfinite(value) && value >= 0.0, what + " must be finite and >= 0, got " + std::to_string(value));
}

}  // namespace

std::size_t Structure::cartIndex(std::string_view cartName) const {
    for (std::size_t i = 0; i < carts.size(); ++i)
        if (carts[i].name == cartName) return i;
    std::string known;
    for (const auto& c : carts) known += (known.empty() ? "" : ", ") + c.name;
    throw std::invalid_argument("structure: unknown cart '" + std::string(cartName) + "' (carts: " + known + ")");
}

bool Structure::isLinear() const {
    for (const auto& s : springs)
        if (s.cubicStiffness != 0.0) return false;
    return std::isinf(actuator.saturation);
}

void Structure::validate() const {
    require(!carts.empty(), "no carts");
    for (const auto& c : carts)
        require(std::isfinite(c.mass) && c.mass > 0.0, "mass of " + c.name + " must be finite and > 0, got " + std::to_string(c.mass));
    auto requireEnd = [&](const std::string& end) {
        if (end != ground) cartIndex(end);
    };
    for (std::size_t i = 0; i < springs.size(); ++i) {
        const auto& s = springs[i];
        const auto label = "spring " + std::to_string(i + 1) + " (" + s.from + " - " + s.to + ")";
        requireEnd(s.from);
        requireEnd(s.to);
        require(s.from != s.to, label + " connects " + s.from + " to itself");
        requireNonNegative(s.stiffness, label + " stiffness k");
        requireNonNegative(s.damping, label + " damping b");
        requireNonNegative(s.cubicStiffness, label + " cubic stiffness");
    }
    cartIndex(actuator.cart);
    requireNonNegative(actuator.gain, "actuator gain");
    require(std::isfinite(actuator.pole) && actuator.pole > 0.0,
            "actuator pole must be finite and > 0 (a stable first-order lag), got " + std::to_string(actuator.pole));
    require(actuator.saturation > 0.0, "actuator saturation must be > 0, got " + std::to_string(actuator.saturation));
    cartIndex(disturbanceCart);
    for (const auto& a : accelerometers) cartIndex(a.cart);
}

}  // namespace avcosim::plant
