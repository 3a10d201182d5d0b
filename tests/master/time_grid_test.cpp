#include "master/stepping/time_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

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

// Units that keep their exact step map for one step length (the plant's zero-order hold) must
// see that length every step, not the rounding of t_{n+1} - t_n (which differs from 1/1600 s on
// more than half the steps of this grid); the points still land within an ulp of t_n + h.
TEST(TimeGrid, EveryWholeStepHasTheNominalLengthBitForBit) {
    const double h = 1.0 / 1600.0;
    const TimeGrid grid(0.0, 20.0, h);
    ASSERT_EQ(grid.steps(), 32000);
    int roundedDifferences = 0;
    for (std::int64_t n = 0; n < grid.steps(); ++n) {
        ASSERT_EQ(grid.stepLength(n), h) << "step " << n;
        const double next = grid.time(n + 1);
        if (grid.time(n + 1) - grid.time(n) != h) ++roundedDifferences;
        ASSERT_LE(std::abs(grid.time(n) + h - next), std::numeric_limits<double>::epsilon() * next) << "step " << n;
    }
    EXPECT_GT(roundedDifferences, 0);  // what the nominal length avoids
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


// The step count of the command line's `--stop-time 1e9 --step 1e-12` (1e21) overflows int64; it is
// refused before any step, as is a grid whose points rounding would merge.
TEST(TimeGrid, RefusesAStepCountItCannotRepresent) {
    try {
        TimeGrid(0.0, 1e9, 1e-12);
        FAIL() << "1e21 steps accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("1e+21 steps, more than 2^53"), std::string::npos) << e.what();
    }
    EXPECT_THROW(TimeGrid(0.0, 1e300, 1e-300), std::invalid_argument);
}

TEST(TimeGrid, RefusesAStepBelowTheResolutionOfTime) {
    // Doubles near 1e9 are 1.19e-7 apart: steps of 1e-8 would give coinciding points.
    try {
        TimeGrid(1e9, 1e9 + 1.0, 1e-8);
        FAIL() << "a step below the resolution of time accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("below the resolution of time near 1000000001 s"), std::string::npos)
            << e.what();
    }
}

TEST(TimeGrid, RefusesARunLongerThanADoubleHolds) {
    EXPECT_THROW(TimeGrid(-1e308, 1e308, 1.0), std::invalid_argument);
    EXPECT_THROW(TimeGrid(0.0, std::numeric_limits<double>::infinity(), 1.0), std::invalid_argument);
}

TEST(TimeGrid, AcceptsALongFineGridWithinBothLimits) {
    // 2^50 steps (below 2^53) of 2^-30 s (doubles near 2^20 s are 2^-32 s apart); binary
    // values, so that the count is exact.
    const TimeGrid grid(0.0, 1048576.0, std::ldexp(1.0, -30));
    EXPECT_EQ(grid.steps(), std::int64_t{1} << 50);
    EXPECT_EQ(grid.time(grid.steps()), 1048576.0);
    EXPECT_GT(grid.time(grid.steps() - 1), grid.time(grid.steps() - 2));
}

}  // namespace
}  // namespace avcosim::master
