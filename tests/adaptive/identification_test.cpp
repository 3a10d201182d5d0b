// NLMS and RLS identify a known FIR system from white-noise excitation.
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/tapped_delay_line.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

using namespace avcosim::adaptive;

namespace {
struct Experiment {
    std::vector<double> truth, input, response;
};

Experiment whiteNoiseExperiment(std::size_t taps, std::size_t samples, double noiseStd) {
    Experiment x;
    x.truth = known::decayingResponse(taps, 2, 11, 0.05);
    x.input = known::whiteNoise(samples, 12);
    x.response = known::convolve(x.truth, x.input);
    const auto noise = known::whiteNoise(samples, 13, noiseStd);
    for (std::size_t n = 0; n < samples; ++n) x.response[n] += noise[n];
    return x;
}

double nlmsMisalignmentDb(const Experiment& x, double stepSize) {
    Nlms nlms({.length = x.truth.size(), .stepSize = stepSize});
    for (std::size_t n = 0; n < x.input.size(); ++n) nlms.adapt(x.input[n], x.response[n]);
    EXPECT_EQ(nlms.status(), FilterStatus::running) << nlms.message();
    return misalignmentDb(nlms.weights(), x.truth);
}
}  // namespace

TEST(Misalignment, IsZeroDbForAZeroEstimateAndPadsShorterEstimates) {
    const std::vector<double> h{1.0, 0.5, 0.25};
    EXPECT_NEAR(misalignmentDb(std::vector<double>(3, 0.0), h), 0.0, 1e-12);
    EXPECT_NEAR(misalignmentDb(std::vector<double>{1.0, 0.5}, h), 10 * std::log10(0.0625 / 1.3125), 1e-12);
    EXPECT_THROW(misalignmentDb(h, std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(NlmsIdentification, NoiseFreeMisalignmentBelowMinus40Db) {
    const auto x = whiteNoiseExperiment(64, 20000, 0.0);
    const double db = nlmsMisalignmentDb(x, 0.5);
    RecordProperty("misalignment_db", known::figure(db));
    EXPECT_LT(db, -40.0);
}

TEST(NlmsIdentification, MeasurementNoiseSetsAFloorThatASmallerStepLowers) {
    // Output power ~ ||h||^2 ~ 10; noise std 0.01 is -50 dB below it.
    const auto x = whiteNoiseExperiment(64, 40000, 1e-2);
    const double fast = nlmsMisalignmentDb(x, 1.0);
    const double slow = nlmsMisalignmentDb(x, 0.1);
    EXPECT_LT(fast, -30.0);
    EXPECT_LT(slow, fast - 5.0);  // steady-state misalignment ~ mu / (2 - mu): about 10 dB apart
}

TEST(NlmsIdentification, ZeroRegularisationWithSilentInputStaysFinite) {
    Nlms nlms({.length = 8, .stepSize = 0.5, .regularisation = 0.0});
    for (int n = 0; n < 100; ++n) EXPECT_EQ(nlms.adapt(0.0, 0.0), 0.0);
    EXPECT_EQ(nlms.status(), FilterStatus::running);
}

TEST(NlmsIdentification, RefusesBadOptions) {
    EXPECT_THROW(Nlms({.length = 0}), std::invalid_argument);
    EXPECT_THROW(Nlms({.length = 4, .stepSize = 0.0}), std::invalid_argument);
    EXPECT_THROW(Nlms({.length = 4, .regularisation = -1.0}), std::invalid_argument);
}

TEST(RlsIdentification, NoiseFreeMisalignmentBelowMinus40Db) {
    const auto x = whiteNoiseExperiment(64, 3000, 0.0);
    Rls rls({.order = 64, .forgettingFactor = 1.0, .initialInverseCovariance = 100.0});
    TappedDelayLine regressor(64);
    for (std::size_t n = 0; n < x.input.size(); ++n) {
        regressor.push(x.input[n]);
        rls.update(regressor.window(), x.response[n]);
    }
    ASSERT_EQ(rls.status(), FilterStatus::running) << rls.message();
    const double db = misalignmentDb(rls.weights(), x.truth);
    RecordProperty("misalignment_db", known::figure(db));
    // The only bias is the initial regularisation 1/p0 against ~3000 samples of unit power.
    EXPECT_LT(db, -40.0);
}
