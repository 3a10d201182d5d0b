#include "core/signal/welch_psd.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace avcosim::signal {

namespace {

// FFTW's planner is not thread-safe; executing a plan is. Plans are made and freed under a lock.
std::mutex& plannerMutex() {
    static std::mutex m;
    return m;
}

struct PlanDeleter {
    void operator()(fftw_plan_s* plan) const {
        std::lock_guard lock(plannerMutex());
        fftw_destroy_plan(plan);
    }
};

std::vector<double> periodicHann(std::size_t n) {
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i)
        w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
    return w;
}

}  // namespace

PowerSpectrum welchPsd(std::span<const double> x, double sampleRateHz, std::size_t segmentLength) {
    if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
        throw std::invalid_argument("Welch PSD: sample rate must be finite and > 0");
    if (segmentLength < 2) throw std::invalid_argument("Welch PSD: segment length must be at least 2");
    if (x.size() < segmentLength)
        throw std::invalid_argument("Welch PSD: " + std::to_string(x.size()) + " samples, fewer than one segment of " +
                                    std::to_string(segmentLength));

    const std::size_t bins = segmentLength / 2 + 1;
    const std::size_t hop = segmentLength / 2;
    const auto window = periodicHann(segmentLength);
    double windowPower = 0.0;
    for (double w : window) windowPower += w * w;

    std::vector<double> segment(segmentLength);
    std::vector<std::complex<double>> spectrum(bins);
    std::unique_ptr<fftw_plan_s, PlanDeleter> plan;
    {
        std::lock_guard lock(plannerMutex());
        plan.reset(fftw_plan_dft_r2c_1d(static_cast<int>(segmentLength), segment.data(),
                                        reinterpret_cast<fftw_complex*>(spectrum.data()), FFTW_ESTIMATE));
    }
    if (!plan) throw std::runtime_error("Welch PSD: FFTW could not plan a transform of length " + std::to_string(segmentLength));

    PowerSpectrum result;
    result.density.assign(bins, 0.0);
    for (std::size_t start = 0; start + segmentLength <= x.size(); start += hop) {
        for (std::size_t i = 0; i < segmentLength; ++i) segment[i] = window[i] * x[start + i];
        fftw_execute(plan.get());
        for (std::size_t k = 0; k < bins; ++k) result.density[k] += std::norm(spectrum[k]);
        ++result.segments;
    }

    const double scale = 1.0 / (sampleRateHz * windowPower * static_cast<double>(result.segments));
    const bool hasNyquistBin = segmentLength % 2 == 0;
    result.frequencyHz.resize(bins);
    result.resolutionHz = sampleRateHz / static_cast<double>(segmentLength);
    for (std::size_t k = 0; k < bins; ++k) {
        // One-sided: every bin but DC (and Nyquist, which has no mirror) carries its mirror image too.
        const bool unpaired = k == 0 || (hasNyquistBin && k == bins - 1);
        result.density[k] *= scale * (unpaired ? 1.0 : 2.0);
        result.frequencyHz[k] = static_cast<double>(k) * result.resolutionHz;
    }
    return result;
}

}  // namespace avcosim::signal
