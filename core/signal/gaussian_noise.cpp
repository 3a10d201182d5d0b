#include "core/signal/gaussian_noise.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace avcosim::signal {

GaussianNoise::GaussianNoise(double standardDeviation, std::uint64_t seed)
    : standardDeviation_(standardDeviation), engine_(seed) {
    if (!std::isfinite(standardDeviation) || standardDeviation < 0.0)
        throw std::invalid_argument("noise standard deviation must be finite and >= 0, got " +
                                    std::to_string(standardDeviation));
}

std::string GaussianNoise::saveState() const {
    std::ostringstream out;
    out << engine_ << ' ' << unit_;
    return out.str();
}

void GaussianNoise::loadState(const std::string& text) {
    std::istringstream in(text);
    std::mt19937_64 engine;
    std::normal_distribution<double> unit;
    in >> engine >> unit;
    if (in.fail()) throw std::invalid_argument("unreadable noise generator state");
    if (unit.param() != unit_.param())
        throw std::invalid_argument("noise generator state holds a distribution other than N(0, 1)");
    engine_ = engine;
    unit_ = unit;
}

}  // namespace avcosim::signal
