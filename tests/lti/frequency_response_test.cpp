#include "core/lti/frequency_response.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include <complex>

namespace avcosim::lti {
namespace {

using cd = std::complex<double>;

TEST(FreqResponse, MatchesTheRationalFunctionOfAResonance) {
    // (s + 2) / (s^2 + 0.2 s + 4): a lightly damped mode at 2 rad/s.
    const StateSpace sys = tf({1, 2}, {1, 0.2, 4});
    for (const double w : {0.0, 0.5, 2.0, 10.0, 1e3}) {
        const cd s(0.0, w);
        const cd expected = (s + 2.0) / (s * s + 0.2 * s + 4.0);
        EXPECT_LT(std::abs(freqResponse(sys, w)(0, 0) - expected), 1e-13 * std::abs(expected)) << "w = " << w;
    }
}

TEST(FreqResponse, DiscreteSystemsAreEvaluatedOnTheUnitCircle) {
    const double Ts = 0.1;
    const StateSpace sys = tf({1}, {1, -0.5}, {}, {}, Ts);
    for (const double w : {0.0, 3.0, 31.0}) {
        const cd z = std::exp(cd(0.0, w * Ts));
        EXPECT_LT(std::abs(freqResponse(sys, w)(0, 0) - 1.0 / (z - 0.5)), 1e-14) << "w = " << w;
    }
}

TEST(FreqResponse, APoleOnTheAxisIsAnError) {
    EXPECT_THROW(freqResponse(tf({1}, {1, 0}), 0.0), std::invalid_argument);
    EXPECT_THROW(freqResponse(tf({1}, {1, 0, 4}), 2.0), std::invalid_argument);
}

TEST(SigmaMax, FindsTheResonancePeak) {
    // 1 / (s^2 + 2 zeta wn s + wn^2) peaks at wn sqrt(1 - 2 zeta^2) with 1 / (2 zeta sqrt(1 - zeta^2)) / wn^2.
    const double zeta = 0.05, wn = 2.0;
    const StateSpace sys = tf({1}, {1, 2 * zeta * wn, wn * wn});
    const PeakGain peak = sigmaMax(sys, logspace(-1, 1, 20001));
    EXPECT_NEAR(peak.value, 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta)) / (wn * wn), 1e-4);
    EXPECT_NEAR(peak.omega, wn * std::sqrt(1 - 2 * zeta * zeta), 1e-3);
}

TEST(Stability, DependsOnTheTimeBase) {
    const StateSpace lag = tf({1}, {1, 0.5});
    EXPECT_TRUE(isStable(lag));
    EXPECT_FALSE(isStable(tf({1}, {1, -0.5})));
    EXPECT_FALSE(isStable(lag, 1.0)) << "margin beyond the pole";
    EXPECT_TRUE(isStable(tf({1}, {1, -0.5}, {}, {}, 0.1))) << "z = 0.5 is inside the unit circle";
    EXPECT_FALSE(isStable(tf({1}, {1, 1.5}, {}, {}, 0.1)));
}

}  // namespace
}  // namespace avcosim::lti
