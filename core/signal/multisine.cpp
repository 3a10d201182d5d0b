#include "core/signal/multisine.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace avcosim::signal {

void Multisine::validate() const {
    const auto n = amplitudes.size();
    if (frequenciesHz.size() != n || phasesRad.size() != n)
        throw std::invalid_argument("multisine: " + std::to_string(n) + " amplitudes, " +
                                    std::to_string(frequenciesHz.size()) + " frequencies and " +
                                    std::to_string(phasesRad.size()) + " phases; the three lists must have the same length");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(amplitudes[i]) || !std::isfinite(frequenciesHz[i]) || !std::isfinite(phasesRad[i]))
            throw std::invalid_argument("multisine: component " + std::to_string(i + 1) + " has a non-finite value");
        if (frequenciesHz[i] < 0.0)
            throw std::invalid_argument("multisine: component " + std::to_string(i + 1) + " has a negative frequency");
    }
}

double Multisine::value(double t) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < amplitudes.size(); ++i)
        sum += amplitudes[i] * std::sin(2.0 * std::numbers::pi * frequenciesHz[i] * t + phasesRad[i]);
    return sum;
}

std::vector<double> randomPhases(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    std::uniform_real_distribution<double> uniform(0.0, 2.0 * std::numbers::pi);
    std::vector<double> phases(count);
    for (auto& p : phases) p = uniform(engine);
    return phases;
}

}  // namespace avcosim::signal
