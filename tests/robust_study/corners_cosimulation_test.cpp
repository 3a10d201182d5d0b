// The four corners of (k, b) co-simulated through the packed units (DisturbanceSource,
// ThreeCartPlant and each packed controller of the study), 100 s at h = 0.01 s. Each design states
// its outcome, as the README claims it: every design but the complex D-K one (whose am3 gain closes
// a loop through the actuator force that Annex A's model leaves out) is stable at every corner,
// with x2 below the open loop's RMS at that corner; the complex D-K design diverges at every corner,
// and the master stops the run naming the controller's non-finite output. The linear loop of the
// plant unit's own model predicts the same outcome (its spectral abscissa's sign).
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
#include <map>
#include <regex>
#include <string>
#include <tuple>

namespace avcosim::master {
namespace {

struct Corner {
    double k, b;
};

enum class Outcome { StableBelowOpenLoop, Diverges };

struct PackedController {
    const char* unit;
    const char* design;  // its resource, as avcosim-robust-design wrote it
    Outcome expected;    // at every corner
};

RobustLoopRun cornerRun(const char* unit, const Corner& c, bool controllerEnabled) {
    RobustLoopRun run{unit, std::nullopt, controllerEnabled, {}, 100.0};
    run.plant.stiffness.assign(4, c.k);
    run.plant.damping.assign(4, c.b);
    return run;
}

RecordedRun runCorner(const RobustLoopRun& run, const std::string& name) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / ("robust_corner_" + name);
    std::filesystem::create_directories(dir);
    const RunRequest request{{std::nullopt, 100.0, 0.01}, Algorithm::Jacobi, {}, dir / "loop.csv"};
    struct RemoveAtExit {
        std::filesystem::path dir;
        ~RemoveAtExit() { std::filesystem::remove_all(dir); }
    } removeAtExit{dir};
    return runRecorded(robustLoopSystem(run), request);
}

constexpr double kScoredFrom = 55.0, kScoredTo = 100.0;

// RMS of x2 over the scored window with the controller disabled, the same disturbance sequence
// (run once per corner).
double openLoopRms(const Corner& c) {
    static std::map<std::pair<double, double>, double> known;
    if (const auto it = known.find({c.k, c.b}); it != known.end()) return it->second;
    const RecordedRun open = runCorner(cornerRun("HinfController", c, false),
                                       "open_" + std::to_string(c.k) + "_" + std::to_string(c.b));
    return known[{c.k, c.b}] = windowedRms(open.series.time(), open.series.column(kRobustX2), kScoredFrom, kScoredTo);
}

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

TEST_P(CornerCosimulation, HasItsStatedOutcome) {
    const auto& [controller, c] = GetParam();
    const std::string where = std::string(controller.unit) + ": k = " + std::to_string(c.k) + ", b = " + std::to_string(c.b);
    const double abscissa = physicalLoopAbscissa(controller, c);
    const RobustLoopRun run = cornerRun(controller.unit, c, true);
    const std::string name = std::string(controller.unit) + "_" + std::to_string(c.k) + "_" + std::to_string(c.b);
    if (controller.expected == Outcome::Diverges) {
        EXPECT_GT(abscissa, 0.0) << where << ": the linear loop is stable";
        try {
            runCorner(run, name);
            ADD_FAILURE() << where << ": the unstable loop ran to the end";
        } catch (const std::runtime_error& e) {
            const std::regex nonFiniteCommand("component 'controller': Real variable 'u1' is -?(inf|nan)");
            EXPECT_TRUE(std::regex_search(e.what(), nonFiniteCommand)) << where << ": " << e.what();
        }
        return;
    }
    EXPECT_LT(abscissa, 0.0) << where << ": the linear loop is unstable";
    const RecordedRun recorded = runCorner(run, name);
    const auto& time = recorded.series.time();
    const auto& x2 = recorded.series.column(kRobustX2);
    ASSERT_TRUE(std::all_of(x2.begin(), x2.end(), [](double v) { return std::isfinite(v); }));
    const double early = windowedRms(time, x2, 10.0, kScoredFrom), late = windowedRms(time, x2, kScoredFrom, kScoredTo);
    EXPECT_LT(late, openLoopRms(c)) << where;
    // A stable loop under the stationary disturbance gives about equal RMS over both windows
    // (measured late / early ratios 0.64 to 1.20 over these designs and corners); growth beyond
    // twice means the loop is not settling.
    EXPECT_LT(late, 2.0 * early) << "x2 grows: " << where;
}

INSTANTIATE_TEST_SUITE_P(
    KAndBRange, CornerCosimulation,
    ::testing::Combine(::testing::Values(PackedController{"HinfController", "hinf", Outcome::StableBelowOpenLoop},
                                         PackedController{"MuController", "mu_complex", Outcome::Diverges},
                                         PackedController{"MixedMuController", "mu_mixed", Outcome::StableBelowOpenLoop},
                                         PackedController{"MixedMuReducedController", "reduced", Outcome::StableBelowOpenLoop},
                                         PackedController{"MuForceTermsController", "mu_force_terms",
                                                          Outcome::StableBelowOpenLoop},
                                         PackedController{"MixedMuForceTermsController", "mu_mixed_force_terms",
                                                          Outcome::StableBelowOpenLoop},
                                         PackedController{"MixedMuForceTermsReducedController", "reduced_force_terms",
                                                          Outcome::StableBelowOpenLoop}),
                       ::testing::Values(Corner{1.5, 0.008}, Corner{1.5, 0.012}, Corner{2.5, 0.008}, Corner{2.5, 0.012})));

}  // namespace
}  // namespace avcosim::master
