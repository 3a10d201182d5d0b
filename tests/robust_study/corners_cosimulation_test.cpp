// The four corners of (k, b) co-simulated through the packed units (DisturbanceSource,
// ThreeCartPlant and each packed controller of the study), 100 s at h = 0.01 s, against what the
// linear loop of the plant unit's own model predicts: where that loop is stable, x2 stays bounded
// and below the open loop's RMS; where it is unstable, the co-simulation diverges too. The designs
// that are meant to run on the plant unit (H-infinity, whose am3 gain is small, and those designed
// on the accelerations as the plant unit measures them) must be stable at every corner.
#include "core/lti/state_space_json.hpp"
#include "core/robust/stability.hpp"
#include "master/studies/robust/robust_loop_system.hpp"
#include "core/robust_problem/disturbance_loop.hpp"
#include "core/robust_problem/real_parameter.hpp"
#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/series_window.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace avcosim::master {
namespace {

struct Corner {
    double k, b;
};

struct PackedController {
    const char* unit;
    const char* design;  // its resource, as avcosim-robust-design wrote it
    bool runsOnThePlantUnit;
};

// Largest real part of the poles of the linear loop: plant unit's model at (k, b) and the controller.
double physicalLoopAbscissa(const PackedController& controller, const Corner& c) {
    plant::Structure structure = robust_problem::testing::robustStudyStructure();
    const auto parameters = robust_problem::studyParameters();
    parameters[0].apply(structure, c.k);
    parameters[1].apply(structure, c.b);
    const lti::StateSpace K = lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/" + controller.design + ".json");
    return robust::spectralAbscissa(robust_problem::physicalDisturbanceLoop(structure, K).A);
}

class CornerCosimulation : public ::testing::TestWithParam<std::tuple<PackedController, Corner>> {};

TEST_P(CornerCosimulation, AgreesWithTheLinearLoop) {
    const auto& [controller, c] = GetParam();
    RobustLoopRun run{controller.unit, std::nullopt, true, {}, 100.0};
    run.plant.stiffness.assign(4, c.k);
    run.plant.damping.assign(4, c.b);
    const auto dir = std::filesystem::path(::testing::TempDir()) /
                     ("robust_corner_" + std::string(controller.unit) + "_" + std::to_string(c.k) + "_" + std::to_string(c.b));
    std::filesystem::create_directories(dir);
    const SystemDescription system = robustLoopSystem(run);
    const RunRequest request{{std::nullopt, 100.0, 0.01}, Algorithm::Jacobi, {}, dir / "loop.csv"};
    const std::string where = std::string(controller.unit) + ": k = " + std::to_string(c.k) + ", b = " + std::to_string(c.b);
    const double abscissa = physicalLoopAbscissa(controller, c);
    if (controller.runsOnThePlantUnit) {
        EXPECT_LT(abscissa, 0.0) << where << ": the linear loop is unstable";
    }
    if (abscissa > 0.0) {
        EXPECT_THROW(runRecorded(system, request), std::runtime_error) << where << ": unstable loop ran to the end";
    } else {
        const RecordedRun recorded = runRecorded(system, request);
        const auto& time = recorded.series.time();
        const auto& x2 = recorded.series.column(kRobustX2);
        ASSERT_TRUE(std::all_of(x2.begin(), x2.end(), [](double v) { return std::isfinite(v); }));
        const double early = windowedRms(time, x2, 10.0, 55.0), late = windowedRms(time, x2, 55.0, 100.0);
        // Open loop the nominal plant reaches an RMS of about 0.033 m.
        EXPECT_LT(late, 0.03) << where;
        EXPECT_LT(late, 3.0 * early) << "x2 grows: " << where;
        EXPECT_LT(*std::max_element(x2.begin(), x2.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }), 0.1);
    }
    std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    KAndBRange, CornerCosimulation,
    ::testing::Combine(::testing::Values(PackedController{"HinfController", "hinf", true},
                                         PackedController{"MuController", "mu_complex", false},
                                         PackedController{"MixedMuController", "mu_mixed", false},
                                         PackedController{"MixedMuReducedController", "reduced", false},
                                         PackedController{"MuForceTermsController", "mu_force_terms", true},
                                         PackedController{"MixedMuForceTermsController", "mu_mixed_force_terms", true},
                                         PackedController{"MixedMuForceTermsReducedController", "reduced_force_terms", true}),
                       ::testing::Values(Corner{1.5, 0.008}, Corner{1.5, 0.012}, Corner{2.5, 0.008}, Corner{2.5, 0.012})));

}  // namespace
}  // namespace avcosim::master
