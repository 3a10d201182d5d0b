// White Gaussian noise held constant over each step and passed through gain / (s + pole).
// The filter is discretised exactly for that held input, so the sequence does not depend on how
// finely the step is resolved, only on the step itself.
#pragma once

#include "signal/gaussian_noise.hpp"

#include <cstdint>
#include <string>

namespace avcosim::signal {

class ColouredNoise {
public:
    // Throws std::invalid_argument unless whiteStd >= 0, gain finite and pole > 0 (stable filter).
    ColouredNoise(double whiteStd, double gain, double pole, std::uint64_t seed);

    // Filter output at the current time (starts at rest: 0).
    double value() const { return output_; }
    // Draws the white sample held over the next h seconds and returns the output h later.
    // The discrete coefficients are recomputed only when h changes; never allocates.
    double advance(double h);

    std::string saveState() const;
    void loadState(const std::string& text);

private:
    GaussianNoise white_;
    double gain_;
    double pole_;
    double output_ = 0.0;
    double cachedStep_ = 0.0;
    double decay_ = 0.0;      // exp(-pole h)
    double inputGain_ = 0.0;  // gain (1 - exp(-pole h)) / pole
};

}  // namespace avcosim::signal
