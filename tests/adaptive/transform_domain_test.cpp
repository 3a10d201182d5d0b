// The sliding DFT against a direct transform, and the transform-domain modified FxLMS (plain and
// feedback forms) in closed loop with known FIR paths: e(n) = d(n) + (S u)(n).
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/sliding_dft.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

using namespace avcosim::adaptive;

namespace {
constexpr double sampleRate = 1600.0;

// X_k = sum_{m<L} r^m x(n-m) exp(-2 pi i k m / L), written out.
std::complex<double> directBin(const std::vector<double>& x, std::size_t n, std::size_t length, std::size_t k,
                               double damping) {
    std::complex<double> sum = 0.0;
    for (std::size_t m = 0; m < length && m <= n; ++m)
        sum += std::pow(damping, double(m)) * x[n - m] *
               std::polar(1.0, -2.0 * std::numbers::pi * double(k * m) / double(length));
    return sum;
}

void expectFeaturesMatch(const SlidingDft& dft, const std::vector<double>& x, std::size_t n, double damping,
                         double tolerance) {
    const std::size_t length = dft.length();
    const auto f = dft.features();
    for (std::size_t j = 0; j < length; ++j) {
        const auto bin = directBin(x, n, length, dft.binOf(j), damping);
        const double expected = (j == 0 || j % 2 == 1) ? bin.real() : bin.imag();
        ASSERT_NEAR(f[j], expected, tolerance) << "feature " << j << " of " << length;
    }
}

// All len(a) + len(b) - 1 samples of a * b.
std::vector<double> fullConvolution(const std::vector<double>& a, std::vector<double> b) {
    b.resize(a.size() + b.size() - 1, 0.0);
    return known::convolve(a, b);
}

// Secondary path with a delay and a ring; primary = S * g, so u = -g * x cancels exactly.
struct Plant {
    std::vector<double> secondary = known::decayingResponse(24, 2, 71, 0.08);
    std::vector<double> target = known::decayingResponse(16, 0, 72, 0.2);  // g
    std::vector<double> primary = fullConvolution(secondary, target);
};

// controller(reference, residual) -> control; returns the residual.
template <class Controller>
std::vector<double> runLoop(const Plant& plant, const std::vector<double>& reference, Controller&& controller) {
    const auto disturbance = known::convolve(plant.primary, reference);
    known::ControlPath secondary(plant.secondary);
    std::vector<double> residual;
    for (std::size_t n = 0; n < reference.size(); ++n) {
        const double e = disturbance[n] + secondary.output();
        secondary.send(controller(reference[n], e));
        residual.push_back(e);
    }
    return residual;
}

double attenuationDb(const std::vector<double>& open, const std::vector<double>& closed, std::size_t window) {
    const std::size_t n = closed.size();
    return 10.0 * std::log10(known::variance(open, n - window, n) / known::variance(closed, n - window, n));
}

// Amplitude of the tone at frequency f in x over [from, to).
double toneAmplitude(const std::vector<double>& x, double f, std::size_t from, std::size_t to) {
    std::complex<double> sum = 0.0;
    for (std::size_t n = from; n < to; ++n)
        sum += x[n] * std::polar(1.0, -2.0 * std::numbers::pi * f * double(n) / sampleRate);
    return 2.0 * std::abs(sum) / double(to - from);
}
}  // namespace

TEST(SlidingDft, EqualsTheDirectTransformOfTheWindowEvenAndOddLengths) {
    const auto x = known::whiteNoise(700, 81);
    for (const std::size_t length : {16u, 15u}) {
        for (const double damping : {1.0, 0.99}) {
            SlidingDft dft(length, damping);
            for (std::size_t n = 0; n < x.size(); ++n) {
                dft.push(x[n]);
                if (n == 5 || n == 699) expectFeaturesMatch(dft, x, n, damping, 1e-11);
            }
        }
    }
}

TEST(SlidingDft, UndampedRecursionStaysWithinRoundingAfterAMillionSamples) {
    const std::size_t samples = 1'000'000, length = 64;
    const auto x = known::whiteNoise(samples, 82);
    SlidingDft dft(length, 1.0);
    for (const double v : x) dft.push(v);
    // |X_k| is about sqrt(L) = 8 here; the drift after 10^6 rotations stays far below it.
    expectFeaturesMatch(dft, x, samples - 1, 1.0, 1e-9);
}

TEST(SlidingDft, RefusesBadDamping) {
    EXPECT_THROW(SlidingDft(8, 0.0), std::invalid_argument);
    EXPECT_THROW(SlidingDft(8, 1.5), std::invalid_argument);
    EXPECT_THROW(SlidingDft(0, 1.0), std::invalid_argument);
}

TEST(TransformDomainFxLms, ConvergesToTheExactControlFilterUnderWhiteReference) {
    const Plant plant;
    TransformDomainFxLms filter({.length = 32, .stepSize = 0.5, .powerWindow = 200}, plant.secondary);
    runLoop(plant, known::whiteNoise(20000, 83), [&](double x, double e) { return filter.step(x, e); });
    ASSERT_EQ(filter.status(), FilterStatus::running) << filter.message();
    std::vector<double> expected(32, 0.0);
    for (std::size_t k = 0; k < plant.target.size(); ++k) expected[k] = -plant.target[k];
    const double db = misalignmentDb(filter.impulseResponse(), expected);
    RecordProperty("misalignment_db", known::figure(db));
    EXPECT_LT(db, -40.0);
}

TEST(TransformDomainFxLms, ConvergesOnAToneFortyDecibelsWeakerAsFastAsOnTheStrongOne) {
    // Two tones on bins of a 64-point transform (25 and 75 Hz at 1600 Hz), the second 40 dB down.
    // Per-bin normalisation gives both the same time constant (about L / mu = 128 samples); plain
    // normalised FxLMS, whose step follows the total power, leaves the weak one almost untouched.
    const Plant plant;
    std::vector<double> x(6000);
    for (std::size_t n = 0; n < x.size(); ++n) x[n] = known::multisine(n, sampleRate, {25, 75}, {1.0, 0.01}, {0.3, 1.1});
    const auto open = known::convolve(plant.primary, x);
    TransformDomainFxLms filter({.length = 64, .stepSize = 0.5, .powerWindow = 400}, plant.secondary);
    for (std::size_t n = 0; n < 400; ++n) filter.observe(x[n]);  // open loop first, as in the units
    FxLms plain({.length = 64, .stepSize = 0.05, .normalised = true}, plant.secondary);  // 0.5 diverges
    const std::vector<double> tail(x.begin() + 400, x.end());
    const auto closed = runLoop(plant, tail, [&](double r, double e) { return filter.step(r, e); });
    const auto plainClosed = runLoop(plant, tail, [&](double r, double e) { return plain.step(r, e); });
    ASSERT_EQ(filter.status(), FilterStatus::running) << filter.message();
    ASSERT_EQ(plain.status(), FilterStatus::running) << plain.message();
    const std::size_t from = 2000, to = 2400;  // 1.25 s after closing; 400 samples = whole periods
    const double weakOpen = toneAmplitude(open, 75, from + 400, to + 400);
    const double weakDb = 20.0 * std::log10(weakOpen / toneAmplitude(closed, 75, from, to));
    const double plainWeakDb = 20.0 * std::log10(weakOpen / toneAmplitude(plainClosed, 75, from, to));
    RecordProperty("weak_tone_attenuation_db", known::figure(weakDb));
    RecordProperty("plain_weak_tone_attenuation_db", known::figure(plainWeakDb));
    EXPECT_GT(weakDb, 40.0);
    EXPECT_LT(plainWeakDb, weakDb - 30.0);
}

TEST(TransformDomainFxLms, WithCompensationACoupledLoopBehavesAsIfUncoupled) {
    const Plant plant;
    const auto coupling = known::decayingResponse(20, 1, 84, 0.2);
    const auto x = known::whiteNoise(4000, 85);
    const TransformDomainFxLmsOptions options{.length = 32, .stepSize = 0.5, .powerWindow = 200};
    TransformDomainFxLms uncoupled(options, plant.secondary), compensated(options, plant.secondary, coupling);
    std::vector<double> reference;
    runLoop(plant, x, [&](double r, double e) {
        reference.push_back(uncoupled.step(r, e));
        return reference.back();
    });
    known::ControlPath couplingPath(coupling);
    std::size_t n = 0;
    runLoop(plant, x, [&](double r, double e) {
        const double u = compensated.step(r + couplingPath.output(), e);
        couplingPath.send(u);
        EXPECT_NEAR(u, reference[n], 1e-9 * (1.0 + std::abs(reference[n]))) << "sample " << n;
        ++n;
        return u;
    });
}

TEST(FeedbackTransformDomainFxLms, CancelsTheStudysSixTonesFromTheResidualAlone) {
    // 10, 15, ..., 60 Hz all sit on bins of a 320-point transform (5 Hz apart at 1600 Hz).
    const Plant plant;
    std::vector<double> x(16000);
    for (std::size_t n = 0; n < x.size(); ++n)
        x[n] = known::multisine(n, sampleRate, {10, 15, 20, 30, 50, 60}, {0.9, 0.8, 0.75, 0.5, 0.4, 0.2},
                                  {0.1, 1.2, 2.3, 0.4, 1.5, 2.6});
    FeedbackTransformDomainFxLms controller({.length = 320, .stepSize = 0.5}, plant.secondary);
    std::vector<double> regenerated;
    const auto residual = runLoop(plant, x, [&](double, double e) {
        const double u = controller.step(e);
        regenerated.push_back(controller.regeneratedReference());
        return u;
    });
    ASSERT_EQ(controller.status(), FilterStatus::running) << controller.message();
    const auto open = known::convolve(plant.primary, x);
    // With the exact path the regenerated reference is the disturbance itself.
    for (std::size_t n = 0; n < open.size(); n += 997) EXPECT_NEAR(regenerated[n], open[n], 1e-9);
    const double db = attenuationDb(open, residual, 3200);
    RecordProperty("attenuation_db", known::figure(db));
    EXPECT_GT(db, 40.0);
}

TEST(TransformDomainFxLms, AWrongSignSecondaryPathIsReportedNotNaN) {
    Plant plant;
    std::vector<double> wrong = plant.secondary;
    for (double& s : wrong) s = -s;
    TransformDomainFxLms filter({.length = 32, .stepSize = 1.0, .powerWindow = 200}, wrong);
    runLoop(plant, known::whiteNoise(20000, 86), [&](double x, double e) {
        const double u = filter.step(x, e);
        EXPECT_TRUE(std::isfinite(u));
        return u;
    });
    EXPECT_EQ(filter.status(), FilterStatus::diverged);
    EXPECT_NE(filter.message().find("transform-domain FxLMS"), std::string::npos) << filter.message();
}

TEST(TransformDomainFxLms, RefusesBadOptions) {
    const std::vector<double> s{0.0, 1.0};
    EXPECT_THROW(TransformDomainFxLms({.length = 0}, s), std::invalid_argument);
    EXPECT_THROW(TransformDomainFxLms({.length = 4, .stepSize = 2.0}, s), std::invalid_argument);
    EXPECT_THROW(TransformDomainFxLms({.length = 4, .leakage = 0.0}, s), std::invalid_argument);
    EXPECT_THROW(TransformDomainFxLms({.length = 4, .powerWindow = 0.5}, s), std::invalid_argument);
    EXPECT_THROW(TransformDomainFxLms({.length = 4, .regularisation = 0.0}, s), std::invalid_argument);
    EXPECT_THROW(TransformDomainFxLms({.length = 4}, {}), std::invalid_argument);
}
