#include "stepping/time_grid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace avcosim::master {
namespace {

TEST(TimeGrid, WholeNumberOfStepsDespiteRoundingInTheRatio) {
    const TimeGrid grid(0.0, 100.0, 0.01);  // 100 / 0.01 is not exactly 10000 in binary
    EXPECT_EQ(grid.steps(), 10000);
    EXPECT_EQ(grid.time(0), 0.0);
    EXPECT_EQ(grid.time(grid.steps()), 100.0);
    EXPECT_NEAR(grid.stepLength(grid.steps() - 1), 0.01, 1e-12);
}

TEST(TimeGrid, LastStepIsShortenedToLandOnTheStopTime) {
    const TimeGrid grid(1.0, 2.0, 0.3);
    ASSERT_EQ(grid.steps(), 4);
    EXPECT_DOUBLE_EQ(grid.time(3), 1.9);
    EXPECT_EQ(grid.time(4), 2.0);
    EXPECT_NEAR(grid.stepLength(3), 0.1, 1e-12);
}

TEST(TimeGrid, PointsComeFromTheIndexSoLongRunsDoNotDrift) {
    const TimeGrid grid(0.0, 1e4, 1e-3);
    double summed = 0.0;
    for (int n = 0; n < 10000000; ++n) summed += 1e-3;
    EXPECT_EQ(grid.steps(), 10000000);
    EXPECT_EQ(grid.time(9999999), 9999999 * 1e-3);
    EXPECT_GT(std::abs(summed - 1e4), 1e-9);  // what the grid avoids
}

TEST(TimeGrid, StepLongerThanTheRunGivesOneShortStep) {
    const TimeGrid grid(0.0, 0.5, 1.0);
    EXPECT_EQ(grid.steps(), 1);
    EXPECT_EQ(grid.stepLength(0), 0.5);
}

TEST(TimeGrid, RejectsNonPositiveStepAndEmptyInterval) {
    EXPECT_THROW(TimeGrid(0.0, 1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(TimeGrid(0.0, 1.0, -0.1), std::invalid_argument);
    EXPECT_THROW(TimeGrid(1.0, 1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(TimeGrid(0.0, std::numeric_limits<double>::quiet_NaN(), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::master
