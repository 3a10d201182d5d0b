// FxLMS, feedback FxLMS and RLS feedforward in closed loop with known FIR paths, and the
// compensation of a known feedback coupling. Every loop computes the residual the same way:
// e(n) = d(n) + (S u)(n), with the controls sent before n.
#include "core/adaptive/coupling_compensator.hpp"
#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "core/adaptive/vector_ops.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace avcosim::adaptive;

namespace {
constexpr double sampleRate = 1600.0;

struct Plant {
    std::vector<double> primary = known::decayingResponse(30, 3, 41);
    std::vector<double> secondary = known::decayingResponse(16, 1, 42);
};

struct LoopRecord {
    std::vector<double> open, residual, control;
    double attenuationDb(std::size_t window) const {
        const std::size_t n = residual.size();
        return 10.0 * std::log10(known::variance(open, n - window, n) / known::variance(residual, n - window, n));
    }
};

// controller(reference, residual) -> control
LoopRecord runLoop(const Plant& plant, const std::vector<double>& reference,
                   const std::function<double(double, double)>& controller) {
    LoopRecord r;
    r.open = known::convolve(plant.primary, reference);
    known::ControlPath secondary(plant.secondary);
    for (std::size_t n = 0; n < reference.size(); ++n) {
        const double e = r.open[n] + secondary.output();
        const double u = controller(reference[n], e);
        secondary.send(u);
        r.residual.push_back(e);
        r.control.push_back(u);
    }
    return r;
}

std::vector<double> sine(std::size_t samples, double frequency) {
    std::vector<double> x(samples);
    for (std::size_t n = 0; n < samples; ++n) x[n] = known::multisine(n, sampleRate, {frequency}, {1.0}, {0.3});
    return x;
}

// The six tones of the study's feedback and RLS experiments (Annex C3 amplitudes).
std::vector<double> studyTones(std::size_t samples) {
    std::vector<double> x(samples);
    for (std::size_t n = 0; n < samples; ++n)
        x[n] = known::multisine(n, sampleRate, {10, 15, 20, 30, 50, 60}, {0.6, 0.5, 0.45, 0.3, 0.2, 0.1},
                                  {0.1, 1.2, 2.3, 0.4, 1.5, 2.6});
    return x;
}
}  // namespace

TEST(FxLms, ExactSecondaryPathCancelsASingleSineBeyond40Db) {
    const Plant plant;
    FxLms fxlms({.length = 16, .stepSize = 2e-3}, plant.secondary);
    const auto r = runLoop(plant, sine(40000, 50.0), [&](double x, double e) { return fxlms.step(x, e); });
    ASSERT_EQ(fxlms.status(), FilterStatus::running) << fxlms.message();
    const double db = r.attenuationDb(4000);
    RecordProperty("attenuation_db", known::figure(db));
    EXPECT_GT(db, 40.0);
}

TEST(FxLms, NormalisedStepCancelsASingleSineBeyond40Db) {
    const Plant plant;
    FxLms fxlms({.length = 16, .stepSize = 0.05, .normalised = true}, plant.secondary);
    const auto r = runLoop(plant, sine(20000, 27.0), [&](double x, double e) { return fxlms.step(x, e); });
    EXPECT_GT(r.attenuationDb(4000), 40.0);
}

TEST(FxLms, LeakageTradesAttenuationForSmallerWeights) {
    const Plant plant;
    FxLms plain({.length = 16, .stepSize = 2e-3}, plant.secondary);
    FxLms leaky({.length = 16, .stepSize = 2e-3, .leakage = 0.999}, plant.secondary);
    const auto x = sine(40000, 50.0);
    const auto rPlain = runLoop(plant, x, [&](double r, double e) { return plain.step(r, e); });
    const auto rLeaky = runLoop(plant, x, [&](double r, double e) { return leaky.step(r, e); });
    EXPECT_LT(asVector(leaky.weights()).norm(), asVector(plain.weights()).norm());
    EXPECT_LT(rLeaky.attenuationDb(4000), rPlain.attenuationDb(4000));
    EXPECT_GT(rLeaky.attenuationDb(4000), 3.0);  // still controlling, only less
}

TEST(FxLms, RefusesBadOptions) {
    const std::vector<double> s{0.0, 1.0};
    EXPECT_THROW(FxLms({.length = 0}, s), std::invalid_argument);
    EXPECT_THROW(FxLms({.length = 4, .stepSize = -1.0}, s), std::invalid_argument);
    EXPECT_THROW(FxLms({.length = 4, .leakage = 0.0}, s), std::invalid_argument);
    EXPECT_THROW(FxLms({.length = 4, .leakage = 1.01}, s), std::invalid_argument);
    EXPECT_THROW(FxLms({.length = 4}, {}), std::invalid_argument);
}

TEST(FeedbackFxLms, RegeneratesTheDisturbanceAndCancelsASineBeyond40Db) {
    const Plant plant;
    FeedbackFxLms controller({.length = 16, .stepSize = 2e-3}, plant.secondary);
    std::vector<double> regenerated;
    const auto r = runLoop(plant, sine(40000, 50.0), [&](double, double e) {
        const double u = controller.step(e);
        regenerated.push_back(controller.regeneratedReference());
        return u;
    });
    ASSERT_EQ(controller.status(), FilterStatus::running) << controller.message();
    // With the exact path the regenerated reference is the disturbance itself.
    for (std::size_t n = 0; n < r.open.size(); n += 997) EXPECT_NEAR(regenerated[n], r.open[n], 1e-9);
    const double db = r.attenuationDb(4000);
    RecordProperty("attenuation_db", known::figure(db));
    EXPECT_GT(db, 40.0);
}

TEST(RlsFeedforward, CancelsTheStudysSixTonesBeyond40Db) {
    const Plant plant;
    // lambda = 1 would keep the start-up transient (regressors not yet filled) in the fit for
    // ever; on these low tones 70 taps need large weights, and that bias holds it near 35 dB.
    RlsFeedforward rls({.order = 70, .forgettingFactor = 0.999, .initialInverseCovariance = 1.0}, plant.secondary);
    const auto r = runLoop(plant, studyTones(16000), [&](double x, double e) { return rls.step(x, e); });
    ASSERT_EQ(rls.status(), FilterStatus::running) << rls.message();
    const double db = r.attenuationDb(3200);
    RecordProperty("attenuation_db", known::figure(db));
    EXPECT_GT(db, 40.0);
}

TEST(CouplingCompensator, RemovesAKnownCouplingExactly) {
    const auto coupling = known::decayingResponse(25, 1, 51);
    CouplingCompensator compensator(coupling);
    known::ControlPath physical(coupling);
    const auto x = known::whiteNoise(3000, 52);
    const auto u = known::whiteNoise(3000, 53);
    for (std::size_t n = 0; n < x.size(); ++n) {
        EXPECT_NEAR(compensator.compensate(x[n] + physical.output()), x[n], 1e-12);
        compensator.record(u[n]);
        physical.send(u[n]);
    }
}

TEST(RlsFeedforward, WithCompensationACoupledLoopBehavesAsIfUncoupled) {
    const Plant plant;
    const auto coupling = known::decayingResponse(25, 1, 54, 0.2);
    const auto tones = studyTones(8000);
    const RlsOptions options{.order = 70, .forgettingFactor = 1.0, .initialInverseCovariance = 1.0};

    RlsFeedforward uncoupled(options, plant.secondary);
    const auto reference = runLoop(plant, tones, [&](double x, double e) { return uncoupled.step(x, e); });

    RlsFeedforward compensated(options, plant.secondary, coupling);
    known::ControlPath couplingPath(coupling);
    double largestCoupling = 0.0;
    const auto coupled = runLoop(plant, tones, [&](double x, double e) {
        largestCoupling = std::max(largestCoupling, std::abs(couplingPath.output()));
        const double u = compensated.step(x + couplingPath.output(), e);
        couplingPath.send(u);
        return u;
    });
    ASSERT_EQ(compensated.status(), FilterStatus::running) << compensated.message();
    EXPECT_GT(largestCoupling, 0.1);  // the coupling is far from negligible...
    for (std::size_t n = 0; n < tones.size(); ++n)  // ...yet the loop is the uncoupled one
        ASSERT_NEAR(coupled.control[n], reference.control[n], 1e-9 * (1.0 + std::abs(reference.control[n])))
            << "sample " << n;
}
