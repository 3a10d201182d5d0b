// Seeded Gaussian white noise whose whole generator state can be saved and restored.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace avcosim::signal {

class GaussianNoise {
public:
    // Throws std::invalid_argument for a negative or non-finite standard deviation.
    GaussianNoise(double standardDeviation, std::uint64_t seed);

    // One sample of N(0, standardDeviation^2); never allocates.
    double next() { return standardDeviation_ * unit_(engine_); }
    double standardDeviation() const { return standardDeviation_; }

    // The engine and the distribution (which caches one spare sample) as text, so that a restored
    // generator continues the very same sequence.
    std::string saveState() const;
    // Throws std::invalid_argument if the text is not a state written by saveState (unreadable, or
    // its distribution is not the unit normal one).
    void loadState(const std::string& text);

private:
    double standardDeviation_;
    std::mt19937_64 engine_;
    std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace avcosim::signal
