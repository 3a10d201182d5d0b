// The unit class itself: integrators, noise, delay, state, errors.
#include "tests/plant/unit_fixture.hpp"
#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace avcosim::plant {
namespace {

using test::PlantUnderTest;

const std::vector<std::string> kOutputs{"x1", "x2", "x3", "v1", "v2", "v3", "a1", "a2", "a3", "am1", "am2", "am3", "fs"};

std::vector<double> outputs(PlantUnderTest& p) {
    std::vector<double> y;
    for (const auto& name : kOutputs) y.push_back(p.real(name));
    return y;
}

// A rich piecewise-constant input pair: two tones in u, another in d.
double commandAt(int k, double h) { return std::sin(2 * std::numbers::pi * 30 * k * h) + 0.3 * std::sin(2 * std::numbers::pi * 7 * k * h); }
double disturbanceAt(int k, double h) { return 0.5 * std::cos(2 * std::numbers::pi * 45 * k * h); }

std::vector<std::vector<double>> simulate(PlantUnderTest& p, double h, int steps, int commandLag = 0) {
    std::vector<std::vector<double>> y;
    for (int k = 0; k < steps; ++k) {
        p.step(k * h, h, k < commandLag ? 0.0 : commandAt(k - commandLag, h), disturbanceAt(k, h));
        y.push_back(outputs(p));
    }
    return y;
}

// Largest error of x2 over the run against the exact map, relative to its peak.
double cvodeError(PlantUnderTest& cvode) {
    PlantUnderTest exact;
    exact.string("structure") = "adaptive_study";
    exact.initialize();
    const double h = 1.0 / 1600;
    const auto a = simulate(exact, h, 800), b = simulate(cvode, h, 800);
    double scale = 0.0, error = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        scale = std::max(scale, std::abs(a[k][1]));
        error = std::max(error, std::abs(a[k][1] - b[k][1]));
    }
    return error / scale;
}

TEST(ThreeCartPlant, TheSetupExperimentToleranceReplacesRelTol) {
    PlantUnderTest strict, loose;
    for (auto* p : {&strict, &loose}) {
        p->string("structure") = "adaptive_study";
        p->string("integrator") = "cvode";
        p->real("relTol") = 1e-10;
        p->real("absTol") = 1e-14;
    }
    loose.context.setupTolerance = 1e-3;
    strict.initialize();
    loose.initialize();
    EXPECT_EQ(strict.unit.activeRelTol(), 1e-10);
    EXPECT_EQ(loose.unit.activeRelTol(), 1e-3);
    EXPECT_NE(std::find(loose.context.messages.begin(), loose.context.messages.end(),
                        "logEvents: CVODE relTol 0.001000 (fmi2SetupExperiment tolerance)"),
              loose.context.messages.end());
    // The tolerance really reaches the solver: seven decades looser is visibly less accurate.
    const double strictError = cvodeError(strict), looseError = cvodeError(loose);
    EXPECT_LT(strictError, 1e-6);
    EXPECT_GT(looseError, 100.0 * strictError);
}

TEST(ThreeCartPlant, DefaultsToTheRobustStudyWithTheExactMap) {
    PlantUnderTest p;
    p.initialize();
    EXPECT_EQ(p.unit.activeIntegrator(), "exact");
    // At rest: a constant disturbance force accelerates cart 1 at once (direct feedthrough), 1/m1.
    p.real("d") = 2.0;
    p.unit.computeOutputs();
    EXPECT_EQ(p.real("a1"), 2.0);
    EXPECT_EQ(p.real("a2"), 0.0);
    EXPECT_EQ(p.real("am1"), 2.0);  // no sensor noise by default
}

TEST(ThreeCartPlant, TheTwoIntegratorsAgree) {
    const double h = 1.0 / 1600;
    PlantUnderTest exact, cvode;
    for (auto* p : {&exact, &cvode}) p->string("structure") = "adaptive_study";
    cvode.string("integrator") = "cvode";
    cvode.real("relTol") = 1e-10;
    cvode.real("absTol") = 1e-14;
    exact.initialize();
    cvode.initialize();
    EXPECT_EQ(exact.unit.activeIntegrator(), "exact");
    EXPECT_EQ(cvode.unit.activeIntegrator(), "cvode");
    const auto a = simulate(exact, h, 1600), b = simulate(cvode, h, 1600);
    for (std::size_t i = 0; i < kOutputs.size(); ++i) {
        double scale = 0.0, error = 0.0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            scale = std::max(scale, std::abs(a[k][i]));
            error = std::max(error, std::abs(a[k][i] - b[k][i]));
        }
        EXPECT_LT(error, 1e-6 * scale) << kOutputs[i];
    }
}

TEST(ThreeCartPlant, InputDelayShiftsByExactlyNSteps) {
    const double h = 0.01;
    const int lag = 5;
    PlantUnderTest delayed, shifted;
    delayed.real("inputDelay") = lag * h;
    delayed.initialize();
    shifted.initialize();
    const auto a = simulate(delayed, h, 400);
    const auto b = simulate(shifted, h, 400, lag);  // the same command, fed 5 steps late
    EXPECT_EQ(a, b);
    EXPECT_NE(a, simulate(shifted, h, 400));  // and the lag is visible
}

TEST(ThreeCartPlant, SensorNoiseIsReproducibleBySeed) {
    const double h = 0.01;
    auto noisy = [&](int seed) {
        PlantUnderTest p;
        p.real("sensorNoiseStd") = 0.1;
        p.integer("noiseSeed") = seed;
        p.initialize();
        return simulate(p, h, 2000);
    };
    const auto a = noisy(3), b = noisy(3), c = noisy(4);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    // am - a is the noise: zero mean, the requested spread; the other outputs are noise-free.
    double sum = 0.0, squares = 0.0;
    for (const auto& y : a) {
        for (int i = 0; i < 3; ++i) {
            const double n = y[9 + i] - y[6 + i];
            sum += n;
            squares += n * n;
        }
    }
    const double count = 3.0 * a.size();
    EXPECT_NEAR(sum / count, 0.0, 5 * 0.1 / std::sqrt(count));
    EXPECT_NEAR(std::sqrt(squares / count), 0.1, 0.005);
    for (std::size_t k = 0; k < a.size(); ++k)
        for (int i = 0; i < 9; ++i) EXPECT_EQ(a[k][i], c[k][i]);
}

TEST(ThreeCartPlant, SavedStateReplaysExactly) {
    const double h = 0.01;
    PlantUnderTest p;
    p.real("sensorNoiseStd") = 0.05;
    p.real("inputDelay") = 3 * h;
    p.initialize();
    for (int k = 0; k < 50; ++k) p.step(k * h, h, commandAt(k, h), disturbanceAt(k, h));
    fmi::StateWriter saved;
    p.unit.saveState(saved);
    std::vector<std::vector<double>> first, second;
    for (int k = 50; k < 100; ++k) {
        p.step(k * h, h, commandAt(k, h), disturbanceAt(k, h));
        first.push_back(outputs(p));
    }
    fmi::StateReader reader(saved.buffer.data(), saved.buffer.size());
    p.unit.loadState(reader);
    EXPECT_TRUE(reader.atEnd());
    for (int k = 50; k < 100; ++k) {
        p.step(k * h, h, commandAt(k, h), disturbanceAt(k, h));
        second.push_back(outputs(p));
    }
    EXPECT_EQ(first, second);
}

TEST(ThreeCartPlant, OverridesReplaceTheFileValues) {
    PlantUnderTest p;
    p.real("m1") = 2.0;
    p.initialize();
    p.real("d") = 1.0;
    p.unit.computeOutputs();
    EXPECT_EQ(p.real("a1"), 0.5);
}

using ThreeCartPlantErrors = test::UrdfVariants;

std::string initializationError(PlantUnderTest& p) {
    try {
        p.initialize();
    } catch (const fmi::UnitError& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(ThreeCartPlantErrors, MissingAndMalformedStructureFiles) {
    PlantUnderTest missing, malformed, unknown;
    missing.string("structure") = "/nonexistent/plant.urdf";
    EXPECT_NE(initializationError(missing).find("no such URDF file"), std::string::npos);
    malformed.string("structure") = variant("</robot>", "").string();
    EXPECT_NE(initializationError(malformed).find("malformed XML"), std::string::npos);
    unknown.string("structure") = "robust";
    EXPECT_NE(initializationError(unknown).find("no such URDF file"), std::string::npos);
}

TEST_F(ThreeCartPlantErrors, BadParameters) {
    auto error = [](auto set) {
        PlantUnderTest p;
        set(p);
        return initializationError(p);
    };
    EXPECT_NE(error([](auto& p) { p.real("k") = -2.0; }).find("parameter k = -2"), std::string::npos);
    EXPECT_NE(error([](auto& p) { p.string("integrator") = "euler"; }).find("'euler'"), std::string::npos);
    EXPECT_NE(error([](auto& p) { p.real("inputDelay") = -1.0; }).find("input delay"), std::string::npos);
    EXPECT_NE(error([](auto& p) { p.real("sensorNoiseStd") = -1.0; }).find("standard deviation"), std::string::npos);
    EXPECT_NE(error([](auto& p) {
                  p.string("integrator") = "cvode";
                  p.real("relTol") = 0.0;
              }).find("tolerances"),
              std::string::npos);
}

TEST_F(ThreeCartPlantErrors, NonlinearStructureNeedsCvode) {
    const auto file = variant(R"(to="cart1" k="2" b="0.01")", R"(to="cart1" k="2" b="0.01" cubic="50")");
    PlantUnderTest exact, automatic;
    exact.string("structure") = automatic.string("structure") = file.string();
    exact.string("integrator") = "exact";
    EXPECT_NE(initializationError(exact).find("needs a linear structure"), std::string::npos);
    automatic.initialize();
    EXPECT_EQ(automatic.unit.activeIntegrator(), "cvode");
}

TEST_F(ThreeCartPlantErrors, TooShortDelayBufferFailsTheStep) {
    PlantUnderTest p;
    p.real("inputDelay") = 0.1;
    p.integer("delayBufferLength") = 5;
    p.initialize();
    try {
        for (int k = 0; k < 20; ++k) p.step(k * 0.01, 0.01, 1.0, 0.0);
        FAIL() << "no error";
    } catch (const fmi::UnitError& e) {
        EXPECT_NE(std::string(e.what()).find("delayBufferLength"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace avcosim::plant
