// The fast transversal RLS against the square-root RLS it must equal, sample by sample, and its
// stability over long runs (3 * 10^5 samples here; bench/adaptive runs 10^7).
#include "core/adaptive/fast_rls.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/tapped_delay_line.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace avcosim::adaptive;

namespace {

// The square-root RLS with the fast filter's prior P(0) = p0 diag(1, lambda, ..., lambda^(N-1))
// (p0 I at lambda = 1), so that both minimise the same cost.
Rls squareRootWithFastPrior(const RlsOptions& options) {
    Rls rls(options);
    for (std::size_t k = 0; k < options.order; ++k)
        rls.covarianceRoot()(Eigen::Index(k), Eigen::Index(k)) =
            std::sqrt(options.initialInverseCovariance * std::pow(options.forgettingFactor, double(k)));
    return rls;
}

struct Comparison {
    double largestGap = 0.0;      // max over samples of |e_fast - e_square_root|
    double errorRms = 0.0;        // rms of the square-root filter's a priori errors
    double firstGap = 0.0, lastGap = 0.0;  // the largest gap over the first and the last tenth
};

// Both filters identify a 24-tap response (longer than the filter) from the input x plus noise
// of std 0.1; the first `history` samples of x only fill the regressors (observe).
Comparison compare(const RlsOptions& options, const std::vector<double>& x, std::size_t history = 0) {
    Rls squareRoot = squareRootWithFastPrior(options);
    FastRls fast(options);
    const auto h = known::decayingResponse(24, 0, 61);
    const auto noise = known::whiteNoise(x.size(), 62, 0.1);
    TappedDelayLine regressor(options.order), response(h.size());
    Comparison c;
    double sumSquares = 0.0;
    const std::size_t rows = x.size() - history;
    for (std::size_t n = 0; n < x.size(); ++n) {
        regressor.push(x[n]);
        response.push(x[n]);
        if (n < history) {
            fast.observe(x[n]);
            continue;
        }
        double d = noise[n];
        for (std::size_t k = 0; k < h.size(); ++k) d += h[k] * response.window()[k];
        const double eSquareRoot = squareRoot.update(regressor.window(), d);
        const double gap = std::abs(fast.update(x[n], d) - eSquareRoot);
        sumSquares += eSquareRoot * eSquareRoot;
        c.largestGap = std::max(c.largestGap, gap);
        const std::size_t row = n - history;
        if (row < rows / 10) c.firstGap = std::max(c.firstGap, gap);
        if (row >= rows - rows / 10) c.lastGap = std::max(c.lastGap, gap);
    }
    EXPECT_EQ(fast.status(), FilterStatus::running) << fast.message();
    EXPECT_EQ(squareRoot.status(), FilterStatus::running) << squareRoot.message();
    c.errorRms = std::sqrt(sumSquares / double(rows));
    return c;
}

// Unit-variance white noise through a resonance with poles at radius 0.9975: a spectrum spanning
// about 110 dB, far from white.
std::vector<double> colouredNoise(std::size_t samples, unsigned seed) {
    const auto e = known::whiteNoise(samples, seed);
    std::vector<double> x(samples);
    double y1 = 0.0, y2 = 0.0;
    for (std::size_t n = 0; n < samples; ++n) {
        x[n] = 1.9 * y1 - 0.995 * y2 + e[n];
        y2 = y1;
        y1 = x[n];
    }
    return x;
}

// The study's six tones with accelerometer-like noise 60 dB below them: with more taps than the
// twelve directions the tones span, the regressor's covariance is nearly singular.
std::vector<double> sixTonesInFaintNoise(std::size_t samples, unsigned seed) {
    auto x = known::whiteNoise(samples, seed, 1e-3);
    for (std::size_t n = 0; n < samples; ++n)
        x[n] += known::multisine(n, 1600.0, {10, 15, 20, 30, 50, 60}, {0.6, 0.5, 0.45, 0.3, 0.2, 0.1},
                                 {0.1, 0.7, 1.3, 2.1, 2.9, 3.7});
    return x;
}

// Rounding errors of the two filters (each about 1e-16 relative per operation, accumulated over
// the run) stay far below this; an unstable error mode would cross it long before the end.
constexpr double kRelativeTolerance = 1e-8;

void expectEqualAndNoGrowth(const Comparison& c) {
    testing::Test::RecordProperty("largest_relative_gap", known::figure(c.largestGap / c.errorRms));
    testing::Test::RecordProperty("first_tenth_gap", known::figure(c.firstGap));
    testing::Test::RecordProperty("last_tenth_gap", known::figure(c.lastGap));
    EXPECT_LT(c.largestGap, kRelativeTolerance * c.errorRms);
    // Growth: the last tenth's gap within a factor 100 of the first tenth's or at rounding level
    // of the errors (1e-13 relative), whichever is larger.
    EXPECT_LT(c.lastGap, std::max(100.0 * c.firstGap, 1e-13 * c.errorRms));
}

}  // namespace

TEST(FastRls, SameAprioriErrorsAsSquareRootRlsAtLambdaOne) {
    // Order 8, unit white input, p0 = 1: a well-conditioned start (the prior weighs as one sample).
    // Measured largest gap: about 1e-14 of the errors' rms, six orders below the tolerance.
    expectEqualAndNoGrowth(compare({.order = 8, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(100'000, 63)));
}

TEST(FastRls, SameAprioriErrorsAsSquareRootRlsBelowLambdaOne) {
    expectEqualAndNoGrowth(compare({.order = 8, .forgettingFactor = 0.999, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(100'000, 64)));
}

TEST(FastRls, StartedWithFullRegressorsSameAsSquareRootGivenFullWindows) {
    // The first regressor holds 8 observed samples: the fit starts as Rls's does with full
    // windows (the covariance start), not prewindowed.
    expectEqualAndNoGrowth(compare({.order = 8, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(100'008, 65), 8));
    expectEqualAndNoGrowth(compare({.order = 8, .forgettingFactor = 0.999, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(100'050, 66), 50));
}

TEST(FastRls, LongRunAtLambdaOneWithoutErrorGrowth) {
    expectEqualAndNoGrowth(compare({.order = 16, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(300'000, 67)));
}

TEST(FastRls, LongRunAtLambda09999WithoutErrorGrowth) {
    expectEqualAndNoGrowth(compare({.order = 16, .forgettingFactor = 0.9999, .initialInverseCovariance = 1.0},
                                   known::whiteNoise(300'000, 68)));
}

TEST(FastRls, LongRunOnNearlySingularColouredReferences) {
    // p0 = 1e-3 against inputs of about 30 (coloured noise) or 1 (tones) rms: well-conditioned.
    expectEqualAndNoGrowth(compare({.order = 16, .forgettingFactor = 1.0, .initialInverseCovariance = 1e-3},
                                   colouredNoise(300'000, 69)));
    expectEqualAndNoGrowth(compare({.order = 32, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0},
                                   sixTonesInFaintNoise(300'000, 70)));
}

TEST(FastRls, SavedStateContinuesExactly) {
    const RlsOptions options{.order = 12, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0};
    const auto x = known::whiteNoise(3000, 71);
    const auto d = known::whiteNoise(3000, 72);
    FastRls original(options), restored(options);
    for (std::size_t n = 0; n < 20; ++n) original.observe(x[n]);
    for (std::size_t n = 20; n < 1500; ++n) original.update(x[n], d[n]);
    restored.state() = original.state();
    restored.inputLine().restore(original.inputLine().storage(), original.inputLine().head());
    for (std::size_t n = 1500; n < x.size(); ++n) ASSERT_EQ(restored.update(x[n], d[n]), original.update(x[n], d[n]));
}

TEST(FastRls, ResetStartsAfresh) {
    const RlsOptions options{.order = 6, .forgettingFactor = 0.99, .initialInverseCovariance = 10.0};
    const auto x = known::whiteNoise(500, 73);
    FastRls fresh(options), reused(options);
    for (std::size_t n = 0; n < x.size(); ++n) reused.update(x[n], 1.0);
    reused.reset();
    for (std::size_t n = 0; n < x.size(); ++n) ASSERT_EQ(reused.update(x[n], x[(n + 7) % x.size()]),
                                                       fresh.update(x[n], x[(n + 7) % x.size()]));
}

TEST(FastRls, RefusesBadOptionsObservingAfterUpdatesAndNonFiniteInput) {
    EXPECT_THROW(FastRls({.order = 0}), std::invalid_argument);
    EXPECT_THROW(FastRls({.order = 3, .forgettingFactor = 1.5}), std::invalid_argument);
    EXPECT_THROW(FastRls({.order = 3, .initialInverseCovariance = -1.0}), std::invalid_argument);
    FastRls rls({.order = 3});
    rls.update(1.0, 2.0);
    EXPECT_THROW(rls.observe(1.0), std::logic_error);
    EXPECT_EQ(rls.update(std::nan(""), 1.0), 0.0);
    EXPECT_EQ(rls.status(), FilterStatus::nonFiniteInput);
    EXPECT_NE(rls.message().find("input"), std::string::npos) << rls.message();
}

TEST(FastRls, ADeadInputWithForgettingIsReportedNotPropagated) {
    // lambda < 1 forgets the prior: over a long zero input the prediction-error energies decay to
    // the smallest subnormal number, and when the input comes back the gains are no longer
    // representable. The filter must stop with a message and output zero, not NaN.
    FastRls rls({.order = 4, .forgettingFactor = 0.9, .initialInverseCovariance = 1.0});
    const auto x = known::whiteNoise(200, 74);
    for (std::size_t n = 0; n < 100; ++n) rls.update(x[n], x[n + 100]);
    for (int n = 0; n < 20000; ++n) rls.update(0.0, 0.0);
    double output = 0.0;
    for (std::size_t n = 0; n < 100 && rls.status() == FilterStatus::running; ++n) output = rls.update(x[n], x[n + 100]);
    EXPECT_EQ(rls.status(), FilterStatus::diverged);
    EXPECT_EQ(output, 0.0);
    EXPECT_NE(rls.message().find("fast RLS stopped at update"), std::string::npos) << rls.message();
}
