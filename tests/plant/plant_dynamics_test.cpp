#include "core/plant/plant_dynamics.hpp"

#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"
#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

#include <array>

namespace avcosim::plant {
namespace {

// For a linear structure the dynamics are the state-space model, term by term.
TEST(PlantDynamics, LinearStructureMatchesPlantModel) {
    for (const auto* name : {"robust_study", "adaptive_study"}) {
        const auto s = loadStructure(test::shippedStructure(name));
        const PlantDynamics dyn(s);
        const auto sys = plantModel(s);
        const std::array<double, 7> state{1e-3, -2e-3, 0.5e-3, 0.1, -0.3, 0.2, 0.7};
        const double u = 0.4, d = -1.3;
        std::array<double, 7> derivative{};
        dyn.derivative(state, u, d, derivative);
        const Eigen::Map<const Eigen::VectorXd> x(state.data(), 7);
        const Eigen::VectorXd expected = sys.A * x + sys.B * Eigen::Vector2d(u, d);
        const Eigen::VectorXd outputs = sys.C * x + sys.D * Eigen::Vector2d(u, d);
        std::array<double, 3> a{};
        dyn.accelerations(state, d, a);
        for (int i = 0; i < 7; ++i) EXPECT_NEAR(derivative[i], expected(i), 1e-12 * (1 + std::abs(expected(i)))) << name << i;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], outputs(6 + i), 1e-12 * (1 + std::abs(outputs(6 + i)))) << name << i;
        EXPECT_EQ(dyn.actuatorForce(state), 0.7);
    }
}

TEST(PlantDynamics, CubicSpringAndSaturation) {
    auto s = loadStructure(test::shippedStructure("robust_study"));
    s.springs[0].cubicStiffness = 100.0;
    s.actuator.saturation = 0.5;
    EXPECT_FALSE(s.isLinear());
    const PlantDynamics dyn(s);
    const std::array<double, 7> state{0.1, 0, 0, 0, 0, 0, 2.0};
    std::array<double, 3> a{};
    dyn.accelerations(state, 0.0, a);
    // Cart 1 at 0.1: wall spring -(2 * 0.1 + 100 * 0.001), coupling spring -(2 * 0.1).
    EXPECT_NEAR(a[0], -0.5, 1e-15);
    EXPECT_NEAR(a[1], 0.2, 1e-15);
    EXPECT_NEAR(a[2], 0.5, 1e-15);  // saturated actuator force on cart 3
    EXPECT_EQ(dyn.actuatorForce(state), 0.5);
}

}  // namespace
}  // namespace avcosim::plant
