// Known systems and signals the adaptive-filter tests are checked against, written
// independently of the library's own delay lines so that they can catch its mistakes.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace avcosim::adaptive::known {

// A decaying random impulse response, leading `delay` taps zero (a plant that reacts late).
inline std::vector<double> decayingResponse(std::size_t length, std::size_t delay, unsigned seed,
                                            double decayPerTap = 0.1) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<double> h(length, 0.0);
    for (std::size_t k = delay; k < length; ++k) h[k] = normal(rng) * std::exp(-decayPerTap * double(k - delay));
    return h;
}

inline std::vector<double> whiteNoise(std::size_t n, unsigned seed, double stddev = 1.0) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, stddev);
    std::vector<double> x(n);
    for (double& v : x) v = normal(rng);
    return x;
}

// Sum of sines sampled at sampleRate: amplitudes[i] sin(2 pi f_i n / fs + phases[i]).
inline double multisine(std::size_t n, double sampleRate, const std::vector<double>& frequencies,
                        const std::vector<double>& amplitudes, const std::vector<double>& phases) {
    double value = 0.0;
    for (std::size_t i = 0; i < frequencies.size(); ++i)
        value += amplitudes[i] * std::sin(2.0 * std::numbers::pi * frequencies[i] * double(n) / sampleRate + phases[i]);
    return value;
}

// Plain convolution of the whole signal, y(n) = sum_k h[k] x(n-k).
inline std::vector<double> convolve(const std::vector<double>& h, const std::vector<double>& x) {
    std::vector<double> y(x.size(), 0.0);
    for (std::size_t n = 0; n < x.size(); ++n)
        for (std::size_t k = 0; k < h.size() && k <= n; ++k) y[n] += h[k] * x[n - k];
    return y;
}

// A path driven by the control, evaluated sample by sample: output(n) uses the controls sent
// before n only (h[0] must be zero for a loop that computes u(n) from the output at n).
class ControlPath {
public:
    explicit ControlPath(std::vector<double> h) : h_(std::move(h)) {}
    double output() const {
        double y = 0.0;
        for (std::size_t k = 1; k < h_.size() && k <= sent_.size(); ++k) y += h_[k] * sent_[sent_.size() - k];
        return y;
    }
    void send(double u) { sent_.push_back(u); }

private:
    std::vector<double> h_;
    std::vector<double> sent_;
};

inline double variance(const std::vector<double>& x, std::size_t from, std::size_t to) {
    double mean = 0.0;
    for (std::size_t n = from; n < to; ++n) mean += x[n];
    mean /= double(to - from);
    double sum = 0.0;
    for (std::size_t n = from; n < to; ++n) sum += (x[n] - mean) * (x[n] - mean);
    return sum / double(to - from);
}

// A figure for RecordProperty, readable at any magnitude.
inline std::string figure(double value) {
    std::ostringstream text;
    text.precision(4);
    text << value;
    return text.str();
}

}  // namespace avcosim::adaptive::known
