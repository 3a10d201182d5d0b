// Time per sample of each adaptive filter at the study's lengths (Annexes B and C): NLMS 800,
// FxLMS 500, feedback FxLMS 800, the transform-domain modified forms at the lengths the adaptive
// study gives them (640 feedforward with a 1600-tap coupling estimate, 800 feedback), and both
// RLS forms (square-root and fast) at the orders of the adaptive study's sweep, 70, 140, 300 and
// 500, alone and as the whole feedforward controller; path estimates of 900 taps as the study's
// NLMS secondary-path estimate, coupling estimate of 800 taps. Figures are printed, not asserted.
#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/fast_rls.hpp"
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "core/adaptive/tapped_delay_line.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

using namespace avcosim::adaptive;

namespace {
// A decaying path estimate: the filters' cost does not depend on the values, only on finite ones.
std::vector<double> pathEstimate(std::size_t taps) {
    std::vector<double> h(taps);
    for (std::size_t k = 0; k < taps; ++k) h[k] = k == 0 ? 0.0 : std::exp(-0.005 * double(k)) * std::sin(0.1 * double(k));
    return h;
}

// Cycled input so that random number generation stays out of the timings.
class Signal {
public:
    Signal() : samples_(4096) {
        std::mt19937 rng(1);
        std::normal_distribution<double> normal;
        for (double& v : samples_) v = normal(rng);
    }
    double next() { return samples_[index_++ & (samples_.size() - 1)]; }

private:
    std::vector<double> samples_;
    std::size_t index_ = 0;
};

void reportPerSample(benchmark::State& state, bool stillRunning) {
    state.SetItemsProcessed(state.iterations());
    state.counters["ns_per_sample"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                           benchmark::Counter::kIs1000);
    if (!stillRunning) state.SkipWithError("filter stopped: timing not representative");
}
}  // namespace

static void BM_Nlms(benchmark::State& state) {
    Nlms nlms({.length = std::size_t(state.range(0)), .stepSize = 0.6});
    Signal x, d;
    for (auto _ : state) benchmark::DoNotOptimize(nlms.adapt(x.next(), 0.1 * d.next()));
    reportPerSample(state, nlms.status() == FilterStatus::running);
}
BENCHMARK(BM_Nlms)->Arg(800);

static void BM_FxLms(benchmark::State& state) {
    FxLms fxlms({.length = std::size_t(state.range(0)), .stepSize = 2.5e-7}, pathEstimate(900));
    Signal x, e;
    for (auto _ : state) benchmark::DoNotOptimize(fxlms.step(x.next(), e.next()));
    reportPerSample(state, fxlms.status() == FilterStatus::running);
}
BENCHMARK(BM_FxLms)->Arg(500);

static void BM_FeedbackFxLms(benchmark::State& state) {
    FeedbackFxLms controller({.length = std::size_t(state.range(0)), .stepSize = 1.8e-7}, pathEstimate(900));
    Signal e;
    // No plant answers the control here, so the error is kept small: the weights then wander
    // slowly instead of running away over the million samples of the timing loop.
    for (auto _ : state) benchmark::DoNotOptimize(controller.step(1e-3 * e.next()));
    reportPerSample(state, controller.status() == FilterStatus::running);
}
BENCHMARK(BM_FeedbackFxLms)->Arg(800);

static void BM_TransformDomainFxLmsWithCoupling(benchmark::State& state) {
    // No plant answers the control here; leakage keeps the weights' random walk bounded.
    TransformDomainFxLms filter({.length = std::size_t(state.range(0)), .stepSize = 0.01, .leakage = 0.99},
                                pathEstimate(900), pathEstimate(1600));
    Signal x, e;
    for (auto _ : state) benchmark::DoNotOptimize(filter.step(x.next(), 1e-3 * e.next()));
    reportPerSample(state, filter.status() == FilterStatus::running);
}
BENCHMARK(BM_TransformDomainFxLmsWithCoupling)->Arg(500)->Arg(640);

static void BM_FeedbackTransformDomainFxLms(benchmark::State& state) {
    FeedbackTransformDomainFxLms controller(
        {.length = std::size_t(state.range(0)), .stepSize = 0.01, .leakage = 0.99}, pathEstimate(1600));
    Signal e;
    // The plant is the estimate itself (its prediction of the controls' effect is added to the
    // residual), so the regenerated reference stays the noise instead of closing a loop.
    for (auto _ : state)
        benchmark::DoNotOptimize(controller.step(1e-3 * e.next() + controller.filter().controlContribution()));
    reportPerSample(state, controller.status() == FilterStatus::running);
}
BENCHMARK(BM_FeedbackTransformDomainFxLms)->Arg(800);

static void BM_Rls(benchmark::State& state) {
    const auto order = std::size_t(state.range(0));
    Rls rls({.order = order, .forgettingFactor = 0.9999, .initialInverseCovariance = 1.0});
    TappedDelayLine regressor(order);
    Signal x, d;
    for (auto _ : state) {
        regressor.push(x.next());
        benchmark::DoNotOptimize(rls.update(regressor.window(), d.next()));
    }
    reportPerSample(state, rls.status() == FilterStatus::running);
}
BENCHMARK(BM_Rls)->Arg(70)->Arg(140)->Arg(300)->Arg(500);

static void BM_FastRls(benchmark::State& state) {
    FastRls rls({.order = std::size_t(state.range(0)), .forgettingFactor = 0.9999, .initialInverseCovariance = 1.0});
    Signal x, d;
    for (auto _ : state) benchmark::DoNotOptimize(rls.update(x.next(), d.next()));
    reportPerSample(state, rls.status() == FilterStatus::running);
}
BENCHMARK(BM_FastRls)->Arg(70)->Arg(140)->Arg(300)->Arg(500);

// The whole controller of the RLS experiment: filtered reference, modified error, coupling
// removed; second argument 0 for the square-root form, 1 for the fast one.
static void BM_RlsFeedforwardWithCoupling(benchmark::State& state) {
    const auto algorithm = state.range(1) == 0 ? RlsAlgorithm::squareRoot : RlsAlgorithm::fast;
    state.SetLabel(algorithm == RlsAlgorithm::fast ? "fast" : "square_root");
    RlsFeedforward controller({.order = std::size_t(state.range(0)), .forgettingFactor = 0.9999,
                               .initialInverseCovariance = 1.0},
                              pathEstimate(900), pathEstimate(800), algorithm);
    Signal x, e;
    for (auto _ : state) benchmark::DoNotOptimize(controller.step(x.next(), 0.01 * e.next()));
    reportPerSample(state, controller.status() == FilterStatus::running);
}
BENCHMARK(BM_RlsFeedforwardWithCoupling)->ArgsProduct({{70, 140, 300, 500}, {0, 1}});
