// White Gaussian noise held constant over each step and passed through gain / (s + pole).
// The filter is discretised exactly for that held input, so the sequence does not depend on how
// finely the step is resolved, only on the step itself.
//
// The white noise is given either per sample (a fixed standard deviation: the spectrum of the
// output then grows with the step) or as the intensity S of a continuous white noise (its
// two-sided power spectral density, E[w(t) w(t+tau)] = S delta(tau)): each sample held over h
// then has the standard deviation sqrt(S / h), the output's spectrum does not depend on h, and
// its stationary variance tends to S gain^2 / (2 pole) as pole * h -> 0.
#pragma once

#include "core/signal/gaussian_noise.hpp"

#include <cstdint>
#include <string>

namespace avcosim::signal {

class ColouredNoise {
public:
    // Throws std::invalid_argument unless whiteStd >= 0, gain finite and pole > 0 (stable filter).
    ColouredNoise(double whiteStd, double gain, double pole, std::uint64_t seed);
    // Throws std::invalid_argument unless intensity > 0 (finite), gain finite and pole > 0.
    static ColouredNoise fromIntensity(double intensity, double gain, double pole, std::uint64_t seed);

    // Filter output at the current time (starts at rest: 0).
    double value() const { return output_; }
    // Draws the white sample held over the next h seconds and returns the output h later.
    // The discrete coefficients are recomputed only when h changes; never allocates.
    double advance(double h);

    std::string saveState() const;
    void loadState(const std::string& text);

private:
    GaussianNoise white_;
    double intensity_ = 0.0;  // > 0: the sample std is sqrt(intensity_ / h), white_ has std 1
    double gain_;
    double pole_;
    double output_ = 0.0;
    double cachedStep_ = 0.0;
    double decay_ = 0.0;      // exp(-pole h)
    double inputGain_ = 0.0;  // gain (1 - exp(-pole h)) / pole, times sqrt(intensity / h) if given
};

}  // namespace avcosim::signal
