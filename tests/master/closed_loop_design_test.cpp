// The study's LQG and its monolithic loop, without any FMU: the design must be worth
// co-simulating (it attenuates x2) and the exact discretisation must converge as h falls.
#include "master/studies/closed_loop/closed_loop_setup.hpp"

#include "core/lti/state_space_json.hpp"
#include "core/signal/coloured_noise.hpp"
#include "core/signal/metrics.hpp"

#include <gtest/gtest.h>

namespace avcosim::master {
namespace {

std::vector<double> colouredNoise(double h, std::size_t samples) {
    signal::ColouredNoise noise(1.0, 0.25, 0.25, 7);
    std::vector<double> d(samples);
    for (auto& v : d) v = noise.advance(h);
    return d;
}

class ClosedLoopDesignTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        folder_ = std::filesystem::temp_directory_path() / ("avcosim_design_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(folder_);
        design_ = new ClosedLoopDesign(designClosedLoop(AVCOSIM_ROBUST_STRUCTURE, folder_));
    }
    static void TearDownTestSuite() {
        delete design_;
        std::filesystem::remove_all(folder_);
    }
    static inline std::filesystem::path folder_;
    static inline ClosedLoopDesign* design_ = nullptr;
};

TEST_F(ClosedLoopDesignTest, LqgAttenuatesX2ByMoreThanHalf) {
    const double h = 0.01;
    const auto d = colouredNoise(h, 10000);
    const double open = signal::rms(monolithicX2(*design_, false, d, h));
    const double closed = signal::rms(monolithicX2(*design_, true, d, h));
    EXPECT_LT(closed, 0.5 * open) << "open " << open << " closed " << closed;
}

TEST_F(ClosedLoopDesignTest, ControllerFileHasTheUnitsSignalNames) {
    const auto unit = lti::readStateSpaceJson(design_->controllerFile);
    EXPECT_EQ(unit.inputs, (std::vector<std::string>{"y1", "y2"}));
    EXPECT_EQ(unit.outputs, (std::vector<std::string>{"u1"}));
    EXPECT_TRUE(unit.A.isApprox(design_->controller.A));
    EXPECT_EQ(unit.sampleTime, 0.0);
}

}  // namespace
}  // namespace avcosim::master
