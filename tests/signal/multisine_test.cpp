#include "core/signal/multisine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace avcosim::signal {
namespace {

TEST(Multisine, ValuesAreTheSumOfItsSines) {
    const Multisine m{{1.0, 0.5}, {2.0, 5.0}, {0.0, std::numbers::pi / 2}};
    m.validate();
    EXPECT_DOUBLE_EQ(m.value(0.0), 0.5);                  // sin(0) + 0.5 sin(pi/2)
    EXPECT_NEAR(m.value(0.125), 1.0 + 0.5 * std::cos(2 * std::numbers::pi * 5 * 0.125), 1e-15);  // quarter period of 2 Hz
    EXPECT_NEAR(m.value(0.05), std::sin(0.2 * std::numbers::pi) + 0.5 * std::cos(0.5 * std::numbers::pi), 1e-15);
}

TEST(Multisine, EmptyIsZero) { EXPECT_EQ(Multisine{}.value(3.0), 0.0); }

TEST(Multisine, MismatchedListsAreRejected) {
    const Multisine m{{1.0, 2.0}, {1.0}, {0.0, 0.0}};
    EXPECT_THROW(m.validate(), std::invalid_argument);
}

TEST(Multisine, NegativeFrequencyIsRejected) {
    const Multisine m{{1.0}, {-1.0}, {0.0}};
    EXPECT_THROW(m.validate(), std::invalid_argument);
}

TEST(Multisine, RandomPhasesAreReproducibleAndInRange) {
    const auto a = randomPhases(50, 7);
    EXPECT_EQ(a, randomPhases(50, 7));
    EXPECT_NE(a, randomPhases(50, 8));
    for (double p : a) {
        EXPECT_GE(p, 0.0);
        EXPECT_LT(p, 2 * std::numbers::pi);
    }
}

}  // namespace
}  // namespace avcosim::signal
