#include "fmu_plant/three_cart_plant/input_delay.hpp"

#include <gtest/gtest.h>

namespace avcosim::plant {
namespace {

TEST(InputDelay, DelaysByExactlyTheStepsItSpans) {
    const double h = 1.0 / 1600;
    InputDelay delay(5 * h, 8);
    for (int k = 0; k < 100; ++k) {
        const double applied = delay.apply(k * h, 1.0 + k);
        EXPECT_EQ(applied, k < 5 ? 0.0 : 1.0 + (k - 5)) << k;
    }
}

TEST(InputDelay, ZeroDelayPassesThrough) {
    InputDelay delay(0.0, 0);
    EXPECT_EQ(delay.apply(0.3, 7.0), 7.0);
}

TEST(InputDelay, DelayBetweenSamplesTakesTheValueHeldAtThatTime) {
    InputDelay delay(0.015, 4);  // 1.5 steps of 0.01
    EXPECT_EQ(delay.apply(0.00, 1.0), 0.0);
    EXPECT_EQ(delay.apply(0.01, 2.0), 0.0);
    EXPECT_EQ(delay.apply(0.02, 3.0), 1.0);  // held at 0.005: the sample from 0.00
    EXPECT_EQ(delay.apply(0.03, 4.0), 2.0);
}

TEST(InputDelay, TooShortABufferIsReported) {
    InputDelay delay(10 * 0.01, 4);
    EXPECT_THROW(
        {
            for (int k = 0; k < 20; ++k) delay.apply(k * 0.01, 1.0);
        },
        std::length_error);
}

TEST(InputDelay, RestoredBufferContinuesIdentically) {
    InputDelay a(3 * 0.01, 5), b(3 * 0.01, 5);
    for (int k = 0; k < 7; ++k) a.apply(k * 0.01, k);
    b.restore(a.samples());
    for (int k = 7; k < 20; ++k) EXPECT_EQ(a.apply(k * 0.01, k), b.apply(k * 0.01, k));
    EXPECT_THROW(b.restore({1.0}), std::invalid_argument);
}

TEST(InputDelay, RejectsNegativeDelay) { EXPECT_THROW(InputDelay(-0.1, 4), std::invalid_argument); }

}  // namespace
}  // namespace avcosim::plant
