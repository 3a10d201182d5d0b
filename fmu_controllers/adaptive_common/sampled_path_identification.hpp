// NLMS identification of one path of a linear plant sampled at the study's rate, as the adaptive
// study identifies the plant (Annex B): white-noise excitation held over each sample, the
// response measured with white sensor noise, an NLMS filter adapted to it. FMI-free: the build
// runs it to make the path estimates the adaptive controller units ship.
#pragma once

#include "core/lti/state_space.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace avcosim::controllers {

struct PathIdentificationSettings {
    std::size_t length = 800;     // FIR taps estimated
    std::size_t samples = 30000;  // Annex B
    double stepSize = 0.6;        // NLMS mu
    double regularisation = 1e-6;
    double excitationStd = 1.0;
    std::uint64_t excitationSeed = 1;
    double sensorNoiseStd = 1e-3;  // m/s^2, the study's accelerometer noise
    std::uint64_t sensorNoiseSeed = 1001;
};

// The NLMS estimate of the response of path (continuous, single-input single-output) sampled at
// adaptive::studySampleRate: at sample n the excitation u(n) is pushed into the filter and the
// response measured at n (produced by u(n-1), u(n-2), ... held, plus noise) is its desired
// signal, so estimate[k] weighs u(n-k) as lti::heldPulseResponse does. Throws
// std::invalid_argument for a path that is not continuous SISO or bad NLMS settings, and
// std::runtime_error when the filter diverges.
std::vector<double> identifySampledPath(const lti::StateSpace& path, const PathIdentificationSettings& settings);

}  // namespace avcosim::controllers
