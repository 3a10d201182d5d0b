// Scores of one controlled run: residual variance in steady-state windows open and closed,
// attenuation, convergence time, control effort, and the best fixed filter of the same length
// (least squares over the same data) as the yardstick.
#pragma once

#include <span>
#include <vector>

namespace avcosim::master::adaptive_study {

struct Window {
    double from = 0.0, to = 0.0;  // s
};

// Samples of x whose time lies in [from, to).
std::span<const double> inWindow(std::span<const double> x, const Window& w, double sampleRate);

struct ControlScores {
    double residualVarOpen = 0.0, residualVarClosed = 0.0, attenuationDb = 0.0;
    // Seconds after enabling until the residual variance (blocks of 0.25 s) comes within 3 dB of the
    // closed-window variance and stays there; negative when it never does.
    double timeTo3dB = -1.0;
    double controlRms = 0.0;  // over the closed window
};

ControlScores scoreRun(std::span<const double> am2, std::span<const double> u, const Window& open,
                       const Window& closed, double enableTime, double sampleRate);

// Attenuation (dB) of the best fixed FIR w of `length` taps acting on a reference r through the
// secondary path s: residual = target + w * (s * r), given filteredReference = s * r over the same
// samples as target. w by least squares (autocorrelation method, slightly regularised: a multisine
// makes the normal equations singular). noiseVar, the sensor noise both residuals carry, is added
// to the variance with and without the filter.
double bestFixedFilterDb(std::span<const double> target, std::span<const double> filteredReference,
                         std::size_t length, double noiseVar);

// y = h * x, the first x.size() samples.
std::vector<double> firFiltered(std::span<const double> h, std::span<const double> x);

}  // namespace avcosim::master::adaptive_study
