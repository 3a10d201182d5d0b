// CVODE against the exact solution, and the ZOH map against a single matrix exponential.
#include "core/plant/linear_models.hpp"
#include "core/plant/plant_dynamics.hpp"
#include "core/plant/structure_loader.hpp"
#include "fmu_plant/three_cart_plant/cvode_stepper.hpp"
#include "fmu_plant/three_cart_plant/zoh_stepper.hpp"
#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace avcosim::plant {
namespace {

using State = std::array<double, 7>;
using Input = std::function<std::array<double, 2>(double t)>;  // (u, d) held from t

std::vector<State> run(PlantStepper& stepper, const Input& input, double h, int steps) {
    State x{};
    std::vector<State> trajectory;
    for (int k = 0; k < steps; ++k) {
        const auto [u, d] = input(k * h);
        stepper.step(k * h, h, u, d, x);
        trajectory.push_back(x);
    }
    return trajectory;
}

// Largest difference of each state, relative to that state's largest magnitude along the reference.
double worstRelativeError(const std::vector<State>& reference, const std::vector<State>& other) {
    double worst = 0.0;
    for (std::size_t i = 0; i < 7; ++i) {
        double scale = 0.0, error = 0.0;
        for (std::size_t k = 0; k < reference.size(); ++k) {
            scale = std::max(scale, std::abs(reference[k][i]));
            error = std::max(error, std::abs(reference[k][i] - other[k][i]));
        }
        worst = std::max(worst, error / scale);
    }
    return worst;
}

struct Case {
    const char* structure;
    double h;
    int steps;
};

class Steppers : public ::testing::TestWithParam<Case> {
protected:
    Structure structure = loadStructure(test::shippedStructure(GetParam().structure));
    PlantDynamics dynamics{structure};
    lti::StateSpace plant = plantModel(structure);
};

TEST_P(Steppers, StepResponseMatchesTheMatrixExponential) {
    const auto [name, h, steps] = GetParam();
    // Unit steps in u and d from rest: x(t) = [exp([A B; 0 0] t)]_12 [u; d], one exponential per t.
    std::vector<State> exact;
    for (int k = 1; k <= steps; ++k) {
        const auto map = lti::discretizeZoh(plant, k * h);
        const Eigen::VectorXd x = map.B * Eigen::Vector2d(1.0, 1.0);
        State s;
        for (int i = 0; i < 7; ++i) s[i] = x(i);
        exact.push_back(s);
    }
    const Input steps11 = [](double) { return std::array<double, 2>{1.0, 1.0}; };
    CvodeStepper cvode(dynamics, 1e-10, 1e-14);
    ZohStepper zoh(plant);
    EXPECT_LT(worstRelativeError(exact, run(cvode, steps11, h, steps)), 1e-6) << name;
    EXPECT_LT(worstRelativeError(exact, run(zoh, steps11, h, steps)), 1e-9) << name;
}

TEST_P(Steppers, SampledSineMatchesTheZohMap) {
    const auto [name, h, steps] = GetParam();
    // Sines near the first mode in u and d, sampled and held: the ZOH map is exact for this input,
    // CVODE restarted at each sample must agree.
    Eigen::EigenSolver<Eigen::MatrixXd> eig(plant.A);
    double slowest = 1e9;
    for (const auto& l : eig.eigenvalues())
        if (l.imag() > 0) slowest = std::min(slowest, std::abs(l));
    const Input sines = [w = slowest](double t) {
        return std::array<double, 2>{std::sin(0.9 * w * t), 0.5 * std::sin(1.3 * w * t + 0.4)};
    };
    CvodeStepper cvode(dynamics, 1e-10, 1e-14);
    ZohStepper zoh(plant);
    EXPECT_LT(worstRelativeError(run(zoh, sines, h, steps), run(cvode, sines, h, steps)), 1e-6) << name;
}

INSTANTIATE_TEST_SUITE_P(BothStudies, Steppers,
                         ::testing::Values(Case{"robust_study", 0.01, 1000}, Case{"adaptive_study", 1.0 / 1600, 1600}),
                         [](const auto& info) { return std::string(info.param.structure); });

TEST(ZohStepper, RecomputesTheMapWhenTheStepChanges) {
    const auto plant = plantModel(loadStructure(test::shippedStructure("robust_study")));
    ZohStepper zoh(plant);
    State a{}, b{};
    zoh.step(0.0, 0.01, 1.0, 0.0, a);
    zoh.step(0.01, 0.03, 1.0, 0.0, a);  // a different step after the first
    const auto map = lti::discretizeZoh(plant, 0.04);
    const Eigen::VectorXd x = map.B.col(0);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(a[i], x(i), 1e-14 + 1e-12 * std::abs(x(i))) << i;
    zoh.step(0.0, 0.04, 1.0, 0.0, b);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(a[i], b[i], 1e-14 + 1e-12 * std::abs(b[i])) << i;
}

TEST(CvodeStepper, RejectsBadTolerances) {
    const PlantDynamics dynamics(loadStructure(test::shippedStructure("robust_study")));
    EXPECT_THROW(CvodeStepper(dynamics, 0.0, 1e-12), std::invalid_argument);
    EXPECT_THROW(CvodeStepper(dynamics, 1e-8, -1.0), std::invalid_argument);
}

TEST(CvodeStepper, FailureNamesTheCall) {
    const PlantDynamics dynamics(loadStructure(test::shippedStructure("adaptive_study")));
    CvodeStepper cvode(dynamics, 1e-8, 1e-12);
    State x{};
    try {
        cvode.step(0.0, 0.0, 0.0, 0.0, x);  // CVODE refuses an output time equal to the start
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("CVode failed (CV_ILL_INPUT): CVODE.CVode: "), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace avcosim::plant
