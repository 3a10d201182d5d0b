// Power spectral density by Welch's method: periodic Hann window, 50 % overlap, one-sided.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::signal {

struct PowerSpectrum {
    std::vector<double> frequencyHz;  // k * sampleRate / segmentLength, k = 0 .. segmentLength / 2
    std::vector<double> density;      // units^2 / Hz, one-sided: sum(density) * resolutionHz = mean square
    double resolutionHz = 0.0;
    std::size_t segments = 0;         // how many segments were averaged
};

// The mean is not removed (as MATLAB's pwelch). Throws std::invalid_argument unless
// sampleRateHz > 0, segmentLength >= 2 and x holds at least one segment.
PowerSpectrum welchPsd(std::span<const double> x, double sampleRateHz, std::size_t segmentLength);

}  // namespace avcosim::signal
