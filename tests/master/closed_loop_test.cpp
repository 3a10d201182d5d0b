// The closed loop through the packed units (DisturbanceSource -> ThreeCartPlant <-> LtiController)
// against the monolithic solution of the same loop, for both orderings and three steps.
#include "tests/master/command_line.hpp"

#include "master/stepping/run_requests.hpp"
#include "master/studies/closed_loop/closed_loop_comparison.hpp"
#include "master/studies/closed_loop/closed_loop_study.hpp"
#include "master/studies/common/recorded_run.hpp"

#include <gtest/gtest.h>

#include <array>
#include <map>

namespace avcosim::master {
namespace {

constexpr double kStop = 100.0;
constexpr double kFrom = 10.0;
constexpr std::array kSteps{0.02, 0.01, 0.005};

class ClosedLoop : public ::testing::TestWithParam<Algorithm> {
protected:
    static void SetUpTestSuite() {
        folder_ = new testing::TempFolder("closed_loop_test");
        design_ = new ClosedLoopDesign(designClosedLoopOnPackedPlant(folder_->path()));
    }
    static void TearDownTestSuite() {
        delete design_;
        delete folder_;
    }

    ClosedLoopComparison runAt(double h) {
        const std::string name = algorithmName(GetParam()) + "_" + std::to_string(h);
        const auto csv = folder_->path() / (name + ".csv");
        const RecordedRun run =
            runRecorded(closedLoopSystem(*design_, {true, kStop}), {{std::nullopt, kStop, h}, GetParam(), {}, csv});
        return compareWithMonolithic(*design_, run.series, h, kFrom, kStop, folder_->path() / (name + "_mono.csv"));
    }

    static inline testing::TempFolder* folder_ = nullptr;
    static inline ClosedLoopDesign* design_ = nullptr;
};

TEST_P(ClosedLoop, RmsOfX2WithinOnePercentOfMonolithicAndErrorFallsWithTheStep) {
    std::map<double, ClosedLoopComparison> byStep;
    for (double h : kSteps) byStep[h] = runAt(h);
    const auto& at10ms = byStep.at(0.01);
    EXPECT_LT(at10ms.rmsGapPercent, 1.0) << "co-sim " << at10ms.cosimRms << " monolithic " << at10ms.monolithicRms;
    EXPECT_GT(at10ms.monolithicRms, 0.0);
    EXPECT_GT(byStep.at(0.02).trajectoryErrorPercent, byStep.at(0.01).trajectoryErrorPercent);
    EXPECT_GT(byStep.at(0.01).trajectoryErrorPercent, byStep.at(0.005).trajectoryErrorPercent);
    for (const auto& [h, c] : byStep)
        std::printf("%s h=%g: rms co-sim %.6g, monolithic %.6g, gap %.4f %%, trajectory error %.4f %%\n",
                    algorithmName(GetParam()).c_str(), h, c.cosimRms, c.monolithicRms, c.rmsGapPercent,
                    c.trajectoryErrorPercent);
}

INSTANTIATE_TEST_SUITE_P(BothOrderings, ClosedLoop, ::testing::Values(Algorithm::Jacobi, Algorithm::GaussSeidel),
                         [](const auto& info) { return info.param == Algorithm::Jacobi ? "Jacobi" : "GaussSeidel"; });

TEST(ClosedLoopOrdering, GaussSeidelReportsTheBrokenCycle) {
    testing::TempFolder folder("closed_loop_order");
    const ClosedLoopDesign design = designClosedLoopOnPackedPlant(folder.path());
    writeClosedLoopSystem(design, {true, 1.0}, folder.path() / "s.ssd");
    const auto summary =
        runSystemFile(folder.path() / "s.ssd", {{std::nullopt, std::nullopt, 0.01}, Algorithm::GaussSeidel, {"plant.x2"}, folder.path() / "o.csv"});
    EXPECT_EQ(summary.steppingOrder, (std::vector<std::string>{"disturbance", "plant", "controller"}));
    ASSERT_EQ(summary.notes.size(), 2u);
    EXPECT_NE(summary.notes[0].find("plant -> controller -> plant"), std::string::npos) << summary.notes[0];
    // The plant's accelerations do not depend directly on u (the actuator has a state): the cycle
    // is no algebraic loop, as the units' ModelStructure says.
    EXPECT_NE(summary.notes[1].find("no algebraic loop"), std::string::npos) << summary.notes[1];
    EXPECT_EQ(summary.rows, 101);  // DefaultExperiment 0..1 s written by the setup, h = 0.01
}

}  // namespace
}  // namespace avcosim::master
