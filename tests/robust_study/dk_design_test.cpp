// The packed complex DK design of the study improves, in complex mu with k and b as repeated
// scalars (its objective), on the unscaled design it starts from: the H-infinity controller of
// the uncertain plant with unit uncertainty channels (DK's step 0).
// A DK iteration that stops at its first D-K step packs that step-0 controller and fails here.
// The record the study reads (designs.json) describes the packed controllers: the mu its DK logs
// give for the chosen step is the mu recomputed here for the packed controller, and each
// truncation has the order the record gives. Every packed mixed design has robust-performance
// mixed mu below 1.
#include "core/robust/hinf_synthesis.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/design_record.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;

// Complex mu with k and b as repeated complex scalars (full D): the packed complex design's objective.
double repeatedScalarMu(const robust::UncertainSystem& plant, const lti::StateSpace& K, const std::vector<double>& grid) {
    const robust::UncertainSystem loop = plant.closeLoop(K, kMeasurements, kControls);
    const robust::MuAnalysis diagonal = robust::robustPerformance(loop, grid, robust::RealParameters::AsComplex, false);
    return robust::robustPerformanceFullScalings(loop, diagonal, robust::RealParameters::AsComplex).upper;
}

TEST(PackedDkDesign, HasLowerComplexMuThanItsUnscaledStart) {
    const robust::UncertainSystem plant = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    const auto grid = analysisGrid(generalizedPlant(robustStudyStructure()));
    const lti::StateSpace start = robust::hinfSynthesis(plant.lft(), kMeasurements, kControls).controller;
    const lti::StateSpace packed = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/mu_complex.json");
    const auto mu = [&](const lti::StateSpace& K) { return repeatedScalarMu(plant, K, grid); };
    const double startMu = mu(start), packedMu = mu(packed);
    EXPECT_LT(packedMu, 0.9 * startMu) << "unscaled start " << startMu << ", packed DK design " << packedMu;
    EXPECT_GT(packed.states(), start.states()) << "a D-K step adds the fitted scales' states";
}

TEST(PackedDesignRecord, DescribesThePackedControllers) {
    const RobustDesigns record = readDesignRecord(ROBUST_DESIGNS_DIR);
    const robust::UncertainSystem plant = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    const auto grid = analysisGrid(generalizedPlant(robustStudyStructure()));
    const auto packed = [](const std::string& key) {
        return lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/" + key + ".json");
    };
    for (const DkRun& run : record.dkRuns) {
        if (run.model != AccelerationModel::Study) continue;  // the force-terms designs: another plant
        SCOPED_TRACE(run.key);
        ASSERT_TRUE(run.failure.empty()) << run.failure;
        const bool mixed = robust::optimisesMixedMu(run.method);
        const auto chosen = std::min_element(run.result.log.begin(), run.result.log.end(), [&](const auto& a, const auto& b) {
            return mixed ? a.mixedMuPeak < b.mixedMuPeak : a.muPeak < b.muPeak;
        });
        ASSERT_NE(chosen, run.result.log.end());
        const lti::StateSpace K = packed(run.key);
        EXPECT_EQ(K.states(), chosen->controllerOrder);
        const double mu = run.method == robust::DkMethod::ComplexMuRepeatedScalars
                              ? repeatedScalarMu(plant, K, grid)
                              : robust::robustPerformance(plant.closeLoop(K, kMeasurements, kControls), grid,
                                                          mixed ? robust::RealParameters::AsReal : robust::RealParameters::AsComplex,
                                                          false)
                                    .peakUpper;
        EXPECT_NEAR(mu, mixed ? chosen->mixedMuPeak : chosen->muPeak, 1e-6 * mu);
    }
    ASSERT_FALSE(record.reductions.empty());
    for (const ReducedDesign& r : record.reductions) {
        SCOPED_TRACE(r.key);
        EXPECT_EQ(packed(r.key).states(), r.order);
        if (r.curve.smallestRobustOrderFullScalings) {
            EXPECT_EQ(r.order, *r.curve.smallestRobustOrderFullScalings);
            const auto point = std::find_if(r.curve.points.begin(), r.curve.points.end(),
                                            [&](const auto& p) { return p.order == r.order; });
            ASSERT_NE(point, r.curve.points.end());
            EXPECT_LT(point->muUpperFullScalings, 1.0);
        }
    }
}

// Each packed mixed design (D-G-K on Annex A's model, D-K weighted towards mixed mu on the
// accelerations with force terms, and the truncation of each) has robust-performance mixed mu
// below 1 by the bound it was chosen by: AB13MD's upper bound, k and b as real scalars, on the
// analysis grid, on the model it was designed on. Only on the grid: between its points that bound
// exceeds 1 for each of them (the robust study's peak table, core/robust/mu_peak), which is why
// the study also reports the full-scaling and lower bounds.
struct PackedMixedDesign {
    const char* key;
    AccelerationModel model;
};

class PackedMixedMuDesign : public ::testing::TestWithParam<PackedMixedDesign> {};

TEST_P(PackedMixedMuDesign, HasRobustPerformanceMixedMuBelowOne) {
    const PackedMixedDesign design = GetParam();
    const robust::UncertainSystem plant =
        uncertainGeneralizedPlant(robustStudyStructure(), studyParameters(), SensorNoise::Independent, design.model);
    const lti::StateSpace K = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/" + design.key + ".json");
    const robust::UncertainSystem loop = plant.closeLoop(K, kMeasurements, kControls);
    const robust::MuAnalysis mu =
        robust::robustPerformance(loop, analysisGrid(generalizedPlant(robustStudyStructure())), robust::RealParameters::AsReal, false);
    EXPECT_LE(mu.peakLower, mu.peakUpper * (1 + 1e-9));
    EXPECT_LT(mu.peakUpper, 1.0) << design.key << ": robust performance mixed mu (AB13MD) at " << mu.peakUpperFrequency << " rad/s";
}

INSTANTIATE_TEST_SUITE_P(Designs, PackedMixedMuDesign,
                         ::testing::Values(PackedMixedDesign{"mu_mixed", AccelerationModel::Study},
                                           PackedMixedDesign{"reduced", AccelerationModel::Study},
                                           PackedMixedDesign{"mu_mixed_force_terms", AccelerationModel::WithForceTerms},
                                           PackedMixedDesign{"reduced_force_terms", AccelerationModel::WithForceTerms}));

}  // namespace
}  // namespace avcosim::robust_problem
