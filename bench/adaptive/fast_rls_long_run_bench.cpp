// The fast RLS beside the square-root RLS over 10^7 samples (about 100 minutes at 1600 Hz), at
// order 16, identifying a 24-tap response from its input plus noise of std 0.1: white input at
// lambda = 1 and 0.9999, and the study's six tones 60 dB above white noise (a nearly singular
// regressor covariance) at lambda = 1. Prints, per case, the largest gap between the two filters'
// a priori errors relative to their rms, over the first and the last million samples: equal
// figures mean no error growth. One iteration each; figures are printed, not asserted.
#include "core/adaptive/fast_rls.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/tapped_delay_line.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace avcosim::adaptive;

namespace {

constexpr std::size_t kOrder = 16, kSamples = 10'000'000, kBlock = 1'000'000;

// The input: white (unit variance), or six tones of the study's amplitudes in white noise of std 1e-3.
class Input {
public:
    Input(bool tones, unsigned seed) : tones_(tones), rng_(seed), noise_(0.0, tones ? 1e-3 : 1.0) {}
    double next() {
        double x = noise_(rng_);
        if (tones_) {
            constexpr double frequencies[] = {10, 15, 20, 30, 50, 60}, amplitudes[] = {0.6, 0.5, 0.45, 0.3, 0.2, 0.1};
            for (int i = 0; i < 6; ++i)
                x += amplitudes[i] * std::sin(2.0 * std::numbers::pi * frequencies[i] * double(n_) / 1600.0 + i);
        }
        ++n_;
        return x;
    }

private:
    bool tones_;
    std::mt19937 rng_;
    std::normal_distribution<double> noise_;
    std::size_t n_ = 0;
};

void longRun(benchmark::State& state, double lambda, bool tones) {
    for (auto _ : state) {
        const RlsOptions options{.order = kOrder, .forgettingFactor = lambda, .initialInverseCovariance = 1.0};
        Rls squareRoot(options);
        // The fast filter's prior, p0 diag(lambda^k), given to the square-root one.
        for (std::size_t k = 0; k < kOrder; ++k)
            squareRoot.covarianceRoot()(Eigen::Index(k), Eigen::Index(k)) = std::sqrt(std::pow(lambda, double(k)));
        FastRls fast(options);
        Input input(tones, 81);
        std::mt19937 rng(82);
        std::normal_distribution<double> normal;
        std::vector<double> response(24);
        for (double& h : response) h = normal(rng);
        TappedDelayLine regressor(kOrder), line(response.size());
        double first = 0.0, last = 0.0, sumSquares = 0.0;
        for (std::size_t n = 0; n < kSamples; ++n) {
            const double x = input.next();
            regressor.push(x);
            line.push(x);
            double d = 0.1 * normal(rng);
            for (std::size_t k = 0; k < response.size(); ++k) d += response[k] * line.window()[k];
            const double e = squareRoot.update(regressor.window(), d);
            const double gap = std::abs(fast.update(x, d) - e);
            sumSquares += e * e;
            if (n < kBlock) first = std::max(first, gap);
            if (n >= kSamples - kBlock) last = std::max(last, gap);
        }
        const double rms = std::sqrt(sumSquares / double(kSamples));
        state.counters["gap_first_1e6_relative"] = first / rms;
        state.counters["gap_last_1e6_relative"] = last / rms;
        if (fast.status() != FilterStatus::running) state.SkipWithError(fast.message().c_str());
        if (squareRoot.status() != FilterStatus::running) state.SkipWithError(squareRoot.message().c_str());
    }
}

}  // namespace

BENCHMARK_CAPTURE(longRun, white_lambda_1, 1.0, false)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(longRun, white_lambda_0_9999, 0.9999, false)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(longRun, six_tones_lambda_1, 1.0, true)->Iterations(1)->Unit(benchmark::kSecond);
