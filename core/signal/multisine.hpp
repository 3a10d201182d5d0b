// Sum of sines: sum_i amplitude_i sin(2 pi frequency_i t + phase_i).
#pragma once

#include <cstdint>
#include <cstddef>
#include <vector>

namespace avcosim::signal {

struct Multisine {
    std::vector<double> amplitudes;
    std::vector<double> frequenciesHz;
    std::vector<double> phasesRad;

    // Throws std::invalid_argument for lists of different lengths, non-finite values or a
    // negative frequency.
    void validate() const;
    // Never allocates.
    double value(double t) const;
};

// count phases drawn uniformly from [0, 2 pi), reproducible from the seed.
std::vector<double> randomPhases(std::size_t count, std::uint64_t seed);

}  // namespace avcosim::signal
