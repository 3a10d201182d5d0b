// The DisturbanceSource unit driven directly.
#include "core/signal/coloured_noise.hpp"
#include "core/signal/metrics.hpp"
#include "tests/plant/unit_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace avcosim::plant {
namespace {

using test::SourceUnderTest;

std::vector<double> run(SourceUnderTest& s, double h, int steps) {
    std::vector<double> d{s.real("d")};
    for (int k = 0; k < steps; ++k) {
        s.unit.doStep(k * h, h);
        d.push_back(s.real("d"));
    }
    return d;
}

TEST(DisturbanceSource, ColouredNoiseIsTheAdaptiveStudysFilterOnSeededNoise) {
    const double h = 1.0 / 1600;
    SourceUnderTest s;
    s.real("filterGain") = 8.0;
    s.real("filterPole") = 10.0;
    s.integer("seed") = 42;
    s.unit.initialize(s.context, 0.0);
    const auto d = run(s, h, 1000);
    signal::ColouredNoise reference(1.0, 8.0, 10.0, 42);
    EXPECT_EQ(d[0], 0.0);
    for (std::size_t k = 1; k < d.size(); ++k) EXPECT_EQ(d[k], reference.advance(h)) << k;
}

// Coloured noise from a white-noise intensity S through 8/(s + 10) (the adaptive study's Wdist):
// the stationary variance is S gain^2 / (2 pole) = 6.4 whatever the step. The estimate over
// T = 2000 s of a process with correlation time 1/pole = 0.1 s has a relative standard error of
// about sqrt(2 / (pole T)) = 1%; the tolerance is 4 of those. The discretisation itself is
// exact for held samples and within 0.1% of the continuous variance at pole h <= 0.1.
TEST(DisturbanceSource, NoiseIntensityGivesTheSameVarianceAtEveryStep) {
    const double intensity = 2.0, gain = 8.0, pole = 10.0, duration = 2000.0, settle = 1.0;
    const double expected = intensity * gain * gain / (2.0 * pole);
    for (const double h : {0.01, 1.0 / 1600}) {
        SourceUnderTest s;
        s.real("noiseIntensity") = intensity;
        s.real("filterGain") = gain;
        s.real("filterPole") = pole;
        s.integer("seed") = 3;
        s.unit.initialize(s.context, 0.0);
        const auto d = run(s, h, static_cast<int>(std::lround(duration / h)));
        const std::vector<double> stationary(d.begin() + std::lround(settle / h), d.end());
        EXPECT_NEAR(signal::variance(stationary) / expected, 1.0, 0.04) << "h = " << h;
    }
}

TEST(DisturbanceSource, SameSeedSameSignal) {
    auto signalFor = [](const char* kind, int seed) {
        SourceUnderTest s;
        s.string("kind") = kind;
        s.integer("seed") = seed;
        s.unit.initialize(s.context, 0.0);
        return run(s, 0.01, 500);
    };
    for (const auto* kind : {"coloured_noise", "white_noise"}) {
        EXPECT_EQ(signalFor(kind, 5), signalFor(kind, 5)) << kind;
        EXPECT_NE(signalFor(kind, 5), signalFor(kind, 6)) << kind;
    }
}

TEST(DisturbanceSource, WhiteNoiseHasItsStandardDeviation) {
    SourceUnderTest s;
    s.string("kind") = "white_noise";
    s.real("noiseStd") = 3.0;
    s.unit.initialize(s.context, 0.0);
    const auto d = run(s, 0.01, 100000);
    EXPECT_NEAR(std::sqrt(signal::variance(d)), 3.0, 0.03);  // ~4 standard errors of the estimate
}

TEST(DisturbanceSource, MultisineAtTheCommunicationPoints) {
    SourceUnderTest s;
    s.string("kind") = "multisine";
    s.string("amplitudes") = "1, 0.5";
    s.string("frequencies") = "10,35";
    s.string("phases") = "0, 1.5";
    s.unit.initialize(s.context, 0.2);
    const double h = 1.0 / 1600;
    for (int k = 0; k < 200; ++k) {
        const double t = 0.2 + k * h;
        EXPECT_NEAR(s.real("d"), std::sin(2 * std::numbers::pi * 10 * t) + 0.5 * std::sin(2 * std::numbers::pi * 35 * t + 1.5), 1e-12);
        s.unit.doStep(t, h);
    }
}

TEST(DisturbanceSource, RandomPhasesComeFromTheSeed) {
    auto firstValues = [](int seed) {
        SourceUnderTest s;
        s.string("kind") = "multisine";
        s.string("amplitudes") = "1,1,1";
        s.string("frequencies") = "10,15,35";
        s.boolean("randomPhases") = true;
        s.integer("seed") = seed;
        s.unit.initialize(s.context, 0.0);
        return run(s, 0.001, 20);
    };
    EXPECT_EQ(firstValues(1), firstValues(1));
    EXPECT_NE(firstValues(1), firstValues(2));
}

TEST(DisturbanceSource, StepAndImpulse) {
    SourceUnderTest step, impulse;
    for (auto* s : {&step, &impulse}) {
        s->real("stepAmplitude") = 2.5;
        s->real("stepTime") = 0.03;  // not exactly representable as 3 * 0.01
    }
    step.string("kind") = "step";
    impulse.string("kind") = "impulse";
    step.unit.initialize(step.context, 0.0);
    impulse.unit.initialize(impulse.context, 0.0);
    EXPECT_EQ(run(step, 0.01, 5), (std::vector<double>{0, 0, 0, 2.5, 2.5, 2.5}));
    EXPECT_EQ(run(impulse, 0.01, 5), (std::vector<double>{0, 0, 0, 2.5, 0, 0}));
}

TEST(DisturbanceSource, SavedStateReplays) {
    SourceUnderTest s;
    s.unit.initialize(s.context, 0.0);
    run(s, 0.01, 30);
    fmi::StateWriter saved;
    s.unit.saveState(saved);
    std::vector<double> first, second;
    for (int k = 30; k < 60; ++k) {
        s.unit.doStep(k * 0.01, 0.01);
        first.push_back(s.real("d"));
    }
    fmi::StateReader reader(saved.buffer.data(), saved.buffer.size());
    s.unit.loadState(reader);
    for (int k = 30; k < 60; ++k) {
        s.unit.doStep(k * 0.01, 0.01);
        second.push_back(s.real("d"));
    }
    EXPECT_EQ(first, second);
}

std::string initializationError(void (*set)(SourceUnderTest&)) {
    SourceUnderTest s;
    set(s);
    try {
        s.unit.initialize(s.context, 0.0);
    } catch (const fmi::UnitError& e) {
        return e.what();
    }
    return "no error";
}

std::string multisineError(const char* amplitudes, const char* frequencies, const char* phases, bool randomPhases) {
    SourceUnderTest s;
    s.string("kind") = "multisine";
    s.string("amplitudes") = amplitudes;
    s.string("frequencies") = frequencies;
    s.string("phases") = phases;
    s.boolean("randomPhases") = randomPhases;
    try {
        s.unit.initialize(s.context, 0.0);
    } catch (const fmi::UnitError& e) {
        return e.what();
    }
    return "no error";
}

TEST(DisturbanceSource, ClearErrors) {
    EXPECT_NE(initializationError([](auto& s) { s.string("kind") = "pink"; }).find("'pink'"), std::string::npos);
    EXPECT_NE(multisineError("1,2", "10", "", false).find("2 amplitudes, 1 frequencies"), std::string::npos);
    EXPECT_NE(multisineError("1", "10 Hz", "", false).find("frequencies: item 1"), std::string::npos);
    EXPECT_NE(multisineError("1", "10", "0", true).find("not both"), std::string::npos);
    EXPECT_NE(multisineError("", "", "", false).find("at least one"), std::string::npos);
    EXPECT_NE(initializationError([](auto& s) { s.real("filterPole") = 0.0; }).find("pole"), std::string::npos);
    EXPECT_NE(initializationError([](auto& s) { s.real("noiseStd") = -1.0; }).find("standard deviation"), std::string::npos);
}

TEST(DisturbanceSource, NoiseIntensityIsForColouredNoiseOnly) {
    EXPECT_NE(initializationError([](auto& s) {
                  s.string("kind") = "white_noise";
                  s.real("noiseIntensity") = 1.0;
              }).find("noiseIntensity applies to coloured_noise"),
              std::string::npos);
    EXPECT_NE(initializationError([](auto& s) { s.real("noiseIntensity") = -1.0; }).find("intensity"), std::string::npos);
}

}  // namespace
}  // namespace avcosim::plant
