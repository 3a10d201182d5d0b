// The robust-performance peak of the packed mixed-mu design with full scalings on the repeated k
// and b: never above AB13MD's diagonal bound nor below the lower bound's peak (each perturbation
// of the lower bound is one of the repeated structure), and on this loop clearly below AB13MD.
#include "core/robust/robust_margins.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;

TEST(FullScalingPeak, OfThePackedMixedDesignLiesBetweenTheBounds) {
    const robust::UncertainSystem plant = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    const auto grid = analysisGrid(generalizedPlant(robustStudyStructure()), 40);
    const lti::StateSpace K = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/mu_mixed.json");
    const robust::UncertainSystem loop = plant.closeLoop(K, kMeasurements, kControls);
    const robust::MuAnalysis diagonal = robust::robustPerformance(loop, grid);
    const robust::FullScalingPeak full = robust::robustPerformanceFullScalings(loop, diagonal);
    EXPECT_LE(full.upper, diagonal.peakUpper);
    EXPECT_GE(full.upper, diagonal.peakLower * (1 - 1e-9));
    EXPECT_GE(full.frequenciesRefined, 1);
    EXPECT_LT(full.upper, 0.97 * diagonal.peakUpper) << "AB13MD " << diagonal.peakUpper << ", lower " << diagonal.peakLower;
}

}  // namespace
}  // namespace avcosim::robust_problem
