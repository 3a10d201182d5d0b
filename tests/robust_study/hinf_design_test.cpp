// The nominal H-infinity design of the robust study: verified optimal gamma, stable closed loop,
// norms recomputed two ways, and the controller as the LtiController reads it.
#include "core/lti/interconnect.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/hinf_design.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace avcosim::robust_problem {
namespace {

const HinfDesign& nominalDesign() {
    static const HinfDesign design = designHinf(generalizedPlant(testing::robustStudyStructure()));
    return design;
}

TEST(HinfDesign, GammaIsVerifiedByTheRecomputedClosedLoop) {
    const HinfDesign& d = nominalDesign();
    const auto& r = d.synthesis;
    EXPECT_TRUE(r.regularization.empty());
    EXPECT_EQ(d.controller.states(), 11);  // full order: the generalized plant's
    EXPECT_TRUE(lti::isStable(r.closedLoop));
    // Bisection brackets the optimum within 1e-3; both recomputed norms lie below the accepted level.
    EXPECT_GT(r.gammaLowerBound, 0.0);
    EXPECT_LE(r.gamma / r.gammaLowerBound - 1.0, 1.01e-3);
    EXPECT_LE(r.closedLoopNormAb13dd, r.gamma * (1 + 1e-6));
    EXPECT_NEAR(r.closedLoopNormSweep / r.closedLoopNormAb13dd, 1.0, 1e-4);
    // An independent recomputation on the closed loop built here from the named controller.
    const lti::StateSpace P = generalizedPlant(testing::robustStudyStructure());
    const lti::StateSpace loop = lti::lowerLft(P, r.controller, kMeasurements, kControls);
    EXPECT_NEAR(robust::hinfNorm(loop).gain / r.closedLoopNormAb13dd, 1.0, 1e-8);
    // No controller does better than the largest level found infeasible.
    EXPECT_GE(r.closedLoopNormAb13dd, r.gammaLowerBound * (1 - 1e-6));
}

TEST(HinfDesign, ControllerReadsAm2Am3AndDrivesU) {
    const HinfDesign& d = nominalDesign();
    EXPECT_EQ(d.controller.inputs, (std::vector<std::string>{"am2", "am3"}));
    EXPECT_EQ(d.controller.outputs, (std::vector<std::string>{"u"}));
    const auto file = std::filesystem::temp_directory_path() / "robust_study_hinf_test.json";
    lti::writeStateSpaceJson(d.controller, file);
    const lti::StateSpace back = lti::readStateSpaceJson(file);
    std::filesystem::remove(file);
    EXPECT_EQ(back.A, d.controller.A);
    EXPECT_EQ(back.D, d.controller.D);
    EXPECT_EQ(back.inputs, d.controller.inputs);
    EXPECT_EQ(back.outputs, d.controller.outputs);
}

TEST(HinfDesign, SharedNoiseNeedsRegularisation) {
    const lti::StateSpace P = generalizedPlant(testing::robustStudyStructure(), {SensorNoise::Shared, false});
    EXPECT_THROW(designHinf(P), std::invalid_argument);
    robust::HinfOptions options;
    options.regularization = 1e-3;
    const HinfDesign d = designHinf(P, options);
    EXPECT_FALSE(d.synthesis.regularization.empty());
    EXPECT_TRUE(lti::isStable(d.synthesis.closedLoop));
    std::printf("shared noise, regularised by 1e-3: gamma %.4f (independent noises: %.4f)\n", d.synthesis.gamma,
                nominalDesign().synthesis.gamma);
}

}  // namespace
}  // namespace avcosim::robust_problem
