// The H-infinity design for the wide-band plant: verified gamma, stable closed loop, and stable as
// the co-simulation runs it; the sampled-loop check itself against a closed form.
#include "core/comparison_design/sampled_loop.hpp"
#include "core/comparison_design/wideband_hinf_design.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/transfer_function.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace avcosim;

plant::Structure adaptiveStructure() { return plant::loadStructure(ADAPTIVE_STUDY_URDF); }

TEST(WidebandHinfDesign, GeneralizedPlantHasTheNamedSignalsAndTheModes) {
    const lti::StateSpace P = comparison_design::widebandGeneralizedPlant(adaptiveStructure(), {});
    EXPECT_EQ(P.inputs, (std::vector<std::string>{"dist", "n1", "n2", "u"}));
    EXPECT_EQ(P.outputs, (std::vector<std::string>{"e1", "e2", "e3", "m1", "m2"}));
    // 6 cart states, actuator, Pade delay, Wdist, WP, Wu.
    EXPECT_EQ(P.states(), 11);
    // The lightly damped modes of the carts are among the poles: 27.2 Hz with damping about 0.017.
    const Eigen::VectorXcd p = lti::poles(P);
    bool found = false;
    for (const auto& z : p)
        if (std::abs(std::abs(z) / (2.0 * M_PI) - 27.2) < 0.3 && -z.real() / std::abs(z) < 0.03) found = true;
    EXPECT_TRUE(found);
}

TEST(WidebandHinfDesign, GammaIsVerifiedAndTheLoopsAreStable) {
    const auto structure = adaptiveStructure();
    const auto design = comparison_design::designWidebandHinf(structure);
    const auto& s = design.synthesis;
    ASSERT_GT(s.gamma, 0.0);
    EXPECT_LE(s.closedLoopNormAb13dd, s.gamma * (1.0 + 1e-6));
    EXPECT_LE(s.closedLoopNormSweep, s.gamma * (1.0 + 1e-6));
    // Optimal to the bisection's tolerance: a level 1 % lower was found not achievable.
    EXPECT_GT(s.gammaLowerBound, 0.99 * s.gamma);
    EXPECT_TRUE(lti::isStable(s.closedLoop));
    EXPECT_EQ(design.controller.inputs, (std::vector<std::string>{"am1", "am2"}));
    EXPECT_EQ(design.controller.outputs, (std::vector<std::string>{"u"}));
    const double radius = comparison_design::sampledLoopSpectralRadius(plant::plantModel(structure), "u", {"a1", "a2"},
                                                                       design.controller, 1.0 / 1600.0);
    EXPECT_LT(radius, 1.0);
}

TEST(WidebandHinfDesign, RefusesAStructureWithoutTheAccelerometers) {
    auto structure = adaptiveStructure();
    structure.accelerometers.clear();
    EXPECT_THROW(comparison_design::widebandGeneralizedPlant(structure, {}), std::invalid_argument);
    comparison_design::WidebandWeights w;
    w.noiseScale = 0.0;
    EXPECT_THROW(comparison_design::widebandGeneralizedPlant(adaptiveStructure(), w), std::invalid_argument);
}

// x' = -x + u, y = x under u = -k y: x(n+1) = (e^-h - k (1 - e^-h)) x(n).
TEST(SampledLoop, StaticGainOnAFirstOrderPlantMatchesTheClosedForm) {
    const lti::StateSpace plant = lti::tf({1.0}, {1.0, 1.0}, "u", "y");
    const double h = 0.1;
    for (const double k : {0.5, 5.0, 30.0}) {
        const lti::StateSpace K = lti::staticGain(Eigen::MatrixXd::Constant(1, 1, -k), {"y"}, {"u"});
        const double expected = std::abs(std::exp(-h) - k * (1.0 - std::exp(-h)));
        EXPECT_NEAR(comparison_design::sampledLoopSpectralRadius(plant, "u", {"y"}, K, h), expected, 1e-12) << k;
    }
}

TEST(SampledLoop, RefusesAControlThatReachesTheMeasurementDirectly) {
    const lti::StateSpace plant = lti::tf({1.0, 0.0}, {1.0, 1.0}, "u", "y");  // s / (s + 1): D = 1
    const lti::StateSpace K = lti::staticGain(Eigen::MatrixXd::Constant(1, 1, -1.0), {"y"}, {"u"});
    EXPECT_THROW(comparison_design::sampledLoopSpectralRadius(plant, "u", {"y"}, K, 0.1), std::invalid_argument);
}

}  // namespace
