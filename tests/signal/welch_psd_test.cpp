#include "core/signal/welch_psd.hpp"

#include "core/signal/gaussian_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace avcosim::signal {
namespace {

double integral(const PowerSpectrum& p, std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t k = from; k <= to; ++k) sum += p.density[k];
    return sum * p.resolutionHz;
}

TEST(WelchPsd, SinePeaksAtItsFrequencyWithItsPower) {
    const double fs = 1600.0, f0 = 50.0, amplitude = 2.0;
    std::vector<double> x(16000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = amplitude * std::sin(2 * std::numbers::pi * f0 * i / fs + 0.3);
    const auto p = welchPsd(x, fs, 1024);

    EXPECT_EQ(p.segments, (x.size() - 1024) / 512 + 1);
    const auto peak = std::distance(p.density.begin(), std::max_element(p.density.begin(), p.density.end()));
    EXPECT_NEAR(p.frequencyHz[peak], f0, p.resolutionHz);
    // Parseval: the whole spectrum integrates to the mean square A^2/2, and the Hann main lobe
    // (peak +- 2 bins) holds nearly all of it.
    EXPECT_NEAR(integral(p, 0, p.density.size() - 1), amplitude * amplitude / 2, 1e-3 * amplitude * amplitude / 2);
    EXPECT_NEAR(integral(p, peak - 2, peak + 2), amplitude * amplitude / 2, 2e-2 * amplitude * amplitude / 2);
}

TEST(WelchPsd, WhiteNoiseIsFlatAtVarianceOverNyquist) {
    const double fs = 1000.0, sigma = 0.5;
    GaussianNoise noise(sigma, 3);
    std::vector<double> x(400000);
    for (auto& v : x) v = noise.next();
    const auto p = welchPsd(x, fs, 256);
    // One-sided white PSD: sigma^2 / (fs / 2). Averaging ~3000 segments leaves a few % scatter per bin.
    const double expected = sigma * sigma / (fs / 2);
    for (std::size_t k = 1; k + 1 < p.density.size(); ++k) EXPECT_NEAR(p.density[k], expected, 0.12 * expected) << k;
    EXPECT_NEAR(integral(p, 0, p.density.size() - 1), sigma * sigma, 0.01 * sigma * sigma);
}

TEST(WelchPsd, RejectsTooShortInput) {
    const std::vector<double> x(100, 1.0);
    EXPECT_THROW(welchPsd(x, 100.0, 256), std::invalid_argument);
    EXPECT_THROW(welchPsd(x, 0.0, 64), std::invalid_argument);
    EXPECT_THROW(welchPsd(x, 100.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::signal
