#include "core/plant/linear_models.hpp"

#include "core/plant/structure_loader.hpp"
#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

namespace avcosim::plant {
namespace {

// Annex A with m = 1, k = 2, b = 0.01, written out the way the study's MATLAB builds it.
TEST(MechanicalModel, EqualsAnnexAExactly) {
    const double m1 = 1, m2 = 1, m3 = 1;
    const double k1 = 2, k2 = 2, k3 = 2, k4 = 2;
    const double b1 = 0.01, b2 = 0.01, b3 = 0.01, b4 = 0.01;
    Eigen::MatrixXd A21(3, 3), A22(3, 3), B2(3, 2);
    A21 << -(k1 + k2) / m1, k2 / m1, 0, k2 / m2, -(k2 + k3) / m2, k3 / m2, 0, k3 / m3, -(k3 + k4) / m3;
    A22 << -(b1 + b2) / m1, b2 / m1, 0, b2 / m2, -(b2 + b3) / m2, b3 / m2, 0, b3 / m3, -(b3 + b4) / m3;
    B2 << 0, 1 / m1, 0, 0, 1 / m3, 0;
    Eigen::MatrixXd A(6, 6), B(6, 2);
    A << Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Identity(3, 3), A21, A22;
    B << Eigen::MatrixXd::Zero(3, 2), B2;

    const auto sys = mechanicalModel(loadStructure(test::shippedStructure("robust_study")));
    EXPECT_TRUE(sys.A == A) << sys.A;
    EXPECT_TRUE(sys.B == B) << sys.B;
    EXPECT_EQ(sys.inputs, (std::vector<std::string>{"fs", "ds"}));
    EXPECT_EQ(sys.outputs, (std::vector<std::string>{"x1", "x2", "x3", "v1", "v2", "v3", "a1", "a2", "a3"}));
    // Positions and velocities are states; accelerations are the bottom rows of A and B.
    EXPECT_TRUE(sys.C.topRows(6) == Eigen::MatrixXd::Identity(6, 6));
    EXPECT_TRUE(sys.D.topRows(6) == Eigen::MatrixXd::Zero(6, 2));
    EXPECT_TRUE(sys.C.bottomRows(3) == A.bottomRows(3));
    EXPECT_TRUE(sys.D.bottomRows(3) == B2);
}

TEST(MechanicalModel, AdaptiveStudyModesAsTheNotesState) {
    // Undamped natural frequencies of the chain: sqrt(k/m (2 - sqrt 2)), sqrt(2 k/m), sqrt(k/m (2 + sqrt 2)):
    // 27.2, 50.3 and 65.8 Hz for m = 0.1, k = 5000.
    const auto sys = mechanicalModel(loadStructure(test::shippedStructure("adaptive_study")));
    Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.A);
    std::vector<double> hz;
    for (const auto& l : eig.eigenvalues())
        if (l.imag() > 0) hz.push_back(std::abs(l) / (2 * M_PI));
    std::sort(hz.begin(), hz.end());
    ASSERT_EQ(hz.size(), 3u);
    EXPECT_NEAR(hz[0], 27.2, 0.05);
    EXPECT_NEAR(hz[1], 50.3, 0.05);
    EXPECT_NEAR(hz[2], 65.8, 0.05);
}

TEST(PlantModel, AddsTheActuatorInFrontOfTheForce) {
    const auto s = loadStructure(test::shippedStructure("adaptive_study"));
    const auto mech = mechanicalModel(s);
    const auto sys = plantModel(s);
    ASSERT_EQ(sys.states(), 7);
    EXPECT_EQ(sys.inputs, (std::vector<std::string>{"u", "d"}));
    ASSERT_EQ(sys.outputs.size(), 10u);
    EXPECT_EQ(sys.outputs.back(), "fs");
    EXPECT_TRUE(sys.A.topLeftCorner(6, 6) == mech.A);
    EXPECT_TRUE(sys.A.col(6).head(6) == mech.B.col(0));
    EXPECT_EQ(sys.A(6, 6), -80.0);
    EXPECT_EQ(sys.B(6, 0), 100.0);
    EXPECT_TRUE(sys.B.col(1).head(6) == mech.B.col(1));
    // u reaches no output directly (the actuator is strictly proper); d reaches a1 only.
    EXPECT_TRUE(sys.D.col(0).isZero());
    EXPECT_EQ(sys.D(6, 1), 10.0);
    EXPECT_EQ(sys.D.col(1).sum(), 10.0);
    // DC gain from u to fs: gain / pole.
    const Eigen::MatrixXd dc = sys.D - sys.C * sys.A.partialPivLu().solve(sys.B);
    EXPECT_NEAR(dc(9, 0), 100.0 / 80.0, 1e-12);
}

}  // namespace
}  // namespace avcosim::plant
