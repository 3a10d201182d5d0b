// The packed DK design of the study improves on the unscaled design it starts from: the
// H-infinity controller of the uncertain plant with unit uncertainty channels (DK's step 0).
// A DK iteration that stops at its first D-K step packs that step-0 controller and fails here.
#include "robust/hinf_synthesis.hpp"
#include "robust/robust_margins.hpp"
#include "lti/state_space_json.hpp"
#include "robust_problem/analysis_grid.hpp"
#include "robust_problem/generalized_plant.hpp"
#include "robust_problem/uncertain_plant.hpp"
#include "study_structure.hpp"

#include <gtest/gtest.h>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;

TEST(PackedDkDesign, HasLowerComplexMuThanItsUnscaledStart) {
    const robust::UncertainSystem plant = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    const auto grid = analysisGrid(generalizedPlant(robustStudyStructure()));
    const lti::StateSpace start = robust::hinfSynthesis(plant.lft(), kMeasurements, kControls).controller;
    const lti::StateSpace packed = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/mu_complex.json");
    const auto mu = [&](const lti::StateSpace& K) {
        return robust::robustPerformance(plant.closeLoop(K, kMeasurements, kControls), grid,
                                         robust::RealParameters::AsComplex, false)
            .peakUpper;
    };
    const double startMu = mu(start), packedMu = mu(packed);
    EXPECT_LT(packedMu, 0.9 * startMu) << "unscaled start " << startMu << ", packed DK design " << packedMu;
    EXPECT_GT(packed.states(), start.states()) << "a D-K step adds the fitted scales' states";
}

}  // namespace
}  // namespace avcosim::robust_problem
