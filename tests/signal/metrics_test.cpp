#include "core/signal/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace avcosim::signal {
namespace {

TEST(Metrics, KnownSequence) {
    const std::vector<double> x{1, 2, 3, 4};
    EXPECT_DOUBLE_EQ(mean(x), 2.5);
    EXPECT_DOUBLE_EQ(variance(x), 1.25);          // ((1.5^2 + 0.5^2) * 2) / 4
    EXPECT_DOUBLE_EQ(rms(x), std::sqrt(7.5));     // (1 + 4 + 9 + 16) / 4
}

TEST(Metrics, SquareWaveHasRmsOfItsAmplitude) {
    std::vector<double> x(1000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = i % 2 ? -3.0 : 3.0;
    EXPECT_DOUBLE_EQ(rms(x), 3.0);
    EXPECT_DOUBLE_EQ(variance(x), 9.0);
}

TEST(Metrics, MovingRmsFollowsEachWindow) {
    const std::vector<double> x{0, 0, 3, 4, 0, 0};
    const auto r = movingRms(x, 2);
    ASSERT_EQ(r.size(), 5u);
    EXPECT_DOUBLE_EQ(r[0], 0.0);
    EXPECT_DOUBLE_EQ(r[1], std::sqrt(4.5));
    EXPECT_DOUBLE_EQ(r[2], std::sqrt(12.5));
    EXPECT_DOUBLE_EQ(r[3], std::sqrt(8.0));
    EXPECT_DOUBLE_EQ(r[4], 0.0);
    EXPECT_THROW(movingRms(x, 0), std::invalid_argument);
    EXPECT_THROW(movingRms(x, 7), std::invalid_argument);
}

TEST(Metrics, AttenuationInDecibels) {
    EXPECT_DOUBLE_EQ(attenuationDb(1.0, 0.01), 20.0);
    EXPECT_DOUBLE_EQ(attenuationDb(2.0, 4.0), -10.0 * std::log10(2.0));
    EXPECT_THROW(attenuationDb(1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(attenuationDb(NAN, 1.0), std::invalid_argument);
}

TEST(Metrics, EmptySequencesAreRejected) {
    const std::vector<double> empty;
    EXPECT_THROW(mean(empty), std::invalid_argument);
    EXPECT_THROW(variance(empty), std::invalid_argument);
    EXPECT_THROW(rms(empty), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::signal
