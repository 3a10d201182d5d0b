// Scores of one controlled run: residual variance in steady-state windows open and closed,
// attenuation, convergence time, control effort, and the best fixed filter of the same length
// (least squares over the same data) as the yardstick.
#pragma once

#include "master/studies/common/series_window.hpp"

#include <span>
#include <vector>

namespace avcosim::master::adaptive_study {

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
// secondary path s, given target (the disturbance at the error sensor) and filtered = s * r over
// a whole record, scored on the samples [from, to), from >= length. The residual there is
//   target + w * (filtered + s * v) + n,
// v and n the white noise of the reference and error sensors (variance noiseVar each). w
// minimises its expected mean square: least squares over the window (covariance method: the
// regressors reach back before `from`, no zero padding, so a cancellable multisine is cancelled
// down to what the noise allows) plus noiseVar * T_s, T_s the autocorrelation matrix of s, the
// price of the reference noise a large filter amplifies. That noise term is what keeps the
// problem well posed for a multisine; the result is the bound an adaptive filter of the same
// length and structure is measured against.
double bestFixedFilterDb(std::span<const double> target, std::span<const double> filtered, std::size_t from,
                         std::size_t to, std::span<const double> secondary, std::size_t length, double noiseVar);

// For each tone frequency (Hz): seconds after enableTime until the tone's amplitude in x, measured
// on 0.4 s blocks (whole periods of every multiple of 2.5 Hz), comes within 3 dB of its amplitude
// over the closed window (or below three times a block's noise level, noiseStd being the std of
// the broadband part of x, e.g. the closed-window residual) and stays
// there up to the end of the closed window; negative when it never does.
std::vector<double> toneConvergenceTimes(std::span<const double> x, std::span<const double> frequenciesHz,
                                         double enableTime, const Window& closed, double sampleRate,
                                         double noiseStd);

// y = h * x, the first x.size() samples.
std::vector<double> firFiltered(std::span<const double> h, std::span<const double> x);

}  // namespace avcosim::master::adaptive_study
