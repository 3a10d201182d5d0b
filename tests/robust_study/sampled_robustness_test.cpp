// Robust stability checked against sampled plants. The H-infinity design: with k and b tied as the
// study ties them, every sample is stable, as the mu lower bound below 1 allows; with the four
// springs and dampers independent the lower bound certifies a destabilising perturbation, and
// samples find them. The packed mu designs (built by avcosim-robust-design): every tied sample
// stable on the model each was designed on, and the mixed robust-stability mu upper bound with
// full scalings below 1 on the grid, which guarantees it.
#include "core/lti/state_space_json.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/hinf_design.hpp"
#include "core/robust_problem/sampled_stability.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;

const lti::StateSpace& hinfController() {
    static const lti::StateSpace K = designHinf(generalizedPlant(robustStudyStructure())).synthesis.controller;
    return K;
}

robust::UncertainSystem closedLoop(const std::vector<RealParameter>& parameters,
                                   const lti::StateSpace& controller = hinfController(),
                                   AccelerationModel model = AccelerationModel::Study) {
    return uncertainGeneralizedPlant(robustStudyStructure(), parameters, SensorNoise::Independent, model)
        .closeLoop(controller, kMeasurements, kControls);
}

TEST(SampledRobustness, EveryOneOfAThousandTiedPlantsIsStable) {
    const SampledStability s = sampledStability(closedLoop(studyParameters()), 7, 1000);
    EXPECT_EQ(s.samples, 1000);
    EXPECT_EQ(s.stable, 1000);
    EXPECT_LT(s.worstSpectralAbscissa, 0.0);
}

TEST(SampledRobustness, IndependentSpringsAreNotRobustlyStableAndSamplesShowIt) {
    const robust::UncertainSystem loop = closedLoop(independentSpringParameters(robustStudyStructure()));
    const auto grid = analysisGrid(loop.nominal(), 60);
    const robust::MuAnalysis mu = robust::robustStability(loop, grid);
    EXPECT_LE(mu.peakLower, mu.peakUpper * (1 + 1e-9));
    ASSERT_GT(mu.peakLower, 1.0) << "a destabilising perturbation inside the set is certified";
    const SampledStability s = sampledStability(loop, 7, 1000);
    EXPECT_LT(s.stable, 1000);
    EXPECT_GT(s.worstSpectralAbscissa, 0.0);
}

struct PackedDesign {
    const char* name;
    AccelerationModel model;  // the one it was designed on
    // Whether AB13MD's bound of robust stability (diagonal scalings) is below 1: the complex
    // design with the force terms does not reach it (about 1.09); the bound with full scalings
    // on the repeated k and b must be below 1 for every design.
    bool diagonalBoundBelowOne;
};

class PackedMuDesign : public ::testing::TestWithParam<PackedDesign> {};

TEST_P(PackedMuDesign, IsRobustlyStableForTiedParameters) {
    const PackedDesign design = GetParam();
    const lti::StateSpace K = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/" + design.name + ".json");
    const robust::UncertainSystem loop = closedLoop(studyParameters(), K, design.model);
    const SampledStability s = sampledStability(loop, 11, 1000);
    EXPECT_EQ(s.samples, 1000);
    EXPECT_EQ(s.stable, 1000) << design.name;
    const robust::MuAnalysis mu = robust::robustStability(loop, analysisGrid(loop.nominal(), 60));
    EXPECT_LE(mu.peakLower, mu.peakUpper * (1 + 1e-9));
    if (design.diagonalBoundBelowOne) {
        EXPECT_LT(mu.peakUpper, 1.0) << design.name << ": mixed mu of robust stability";
    }
    const robust::FullScalingPeak full = robust::robustStabilityFullScalings(loop, mu);
    EXPECT_LE(full.upper, mu.peakUpper);
    EXPECT_GE(full.upper, mu.peakLower * (1 - 1e-9));
    EXPECT_LT(full.upper, 1.0) << design.name << ": mixed mu of robust stability with full scalings";
}

INSTANTIATE_TEST_SUITE_P(Designs, PackedMuDesign,
                         ::testing::Values(PackedDesign{"mu_complex", AccelerationModel::Study, true},
                                           PackedDesign{"mu_mixed", AccelerationModel::Study, true},
                                           PackedDesign{"reduced", AccelerationModel::Study, true},
                                           PackedDesign{"mu_force_terms", AccelerationModel::WithForceTerms, false},
                                           PackedDesign{"mu_mixed_force_terms", AccelerationModel::WithForceTerms, true},
                                           PackedDesign{"reduced_force_terms", AccelerationModel::WithForceTerms, true}));

}  // namespace
}  // namespace avcosim::robust_problem
