#include "core/robust/frequency_response.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/robust/slicot.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

using testing::makeSystem;
using testing::secondOrder;

TEST(PeakGain, FirstOrderLagHasUnitPeakAtZeroFrequency) {
    const auto sys = makeSystem(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                                Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    const PeakGain byAb13dd = hinfNorm(sys);
    const PeakGain bySweep = peakGainBySweep(sys);
    EXPECT_NEAR(byAb13dd.gain, 1.0, 1e-9);
    EXPECT_NEAR(bySweep.gain, 1.0, 1e-12);
    EXPECT_NEAR(byAb13dd.frequency, 0.0, 1e-6);
}

TEST(PeakGain, LightlyDampedResonanceMatchesClosedForm) {
    // Peak 1 / (2 zeta sqrt(1 - zeta^2)) at wn sqrt(1 - 2 zeta^2).
    const double wn = 1.4, zeta = 0.004;
    const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
    const double peakFrequency = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
    const auto sys = secondOrder(wn, zeta);
    const PeakGain byAb13dd = hinfNorm(sys);
    const PeakGain bySweep = peakGainBySweep(sys);
    EXPECT_NEAR(byAb13dd.gain / peak, 1.0, 1e-8);
    EXPECT_NEAR(bySweep.gain / peak, 1.0, 1e-10);
    EXPECT_NEAR(byAb13dd.frequency, peakFrequency, 1e-5);
    EXPECT_NEAR(bySweep.frequency, peakFrequency, 1e-5);
}

TEST(PeakGain, PeakAtInfiniteFrequencyIsReportedAsInfinity) {
    // (10 s + 1) / (s + 1): gain rises from 1 at DC to 10 at infinity.
    const auto sys = makeSystem(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                                Eigen::MatrixXd::Constant(1, 1, -9.0), Eigen::MatrixXd::Constant(1, 1, 10.0));
    const PeakGain byAb13dd = hinfNorm(sys);
    EXPECT_NEAR(byAb13dd.gain, 10.0, 1e-8);
    EXPECT_TRUE(std::isinf(byAb13dd.frequency));
    EXPECT_NEAR(peakGainBySweep(sys).gain, 10.0, 1e-9);
}

TEST(PeakGain, MimoDiagonalSystemTakesTheLargerChannel) {
    // diag(1/(s+1), 3/(s+2)): channel peaks 1 and 1.5, both at DC.
    Eigen::MatrixXd A = Eigen::Vector2d(-1, -2).asDiagonal();
    Eigen::MatrixXd C = Eigen::Vector2d(1, 3).asDiagonal();
    const auto sys = makeSystem(A, Eigen::MatrixXd::Identity(2, 2), C, Eigen::MatrixXd::Zero(2, 2));
    EXPECT_NEAR(hinfNorm(sys).gain, 1.5, 1e-9);
    EXPECT_NEAR(peakGainBySweep(sys).gain, 1.5, 1e-12);
}

TEST(PeakGain, BothMethodsAgreeOnRandomStableSystems) {
    std::mt19937 rng(20150414);
    for (int trial = 0; trial < 30; ++trial) {
        const int n = 1 + trial % 9, m = 1 + trial % 3, p = 1 + (trial / 3) % 3;
        const auto sys = testing::randomStable(n, m, p, rng);
        const double byAb13dd = hinfNorm(sys).gain;
        const double bySweep = peakGainBySweep(sys).gain;
        // The sweep samples the true peak from below; AB13DD is accurate to its tolerance.
        EXPECT_LE(bySweep, byAb13dd * (1 + 1e-8)) << "trial " << trial;
        EXPECT_NEAR(bySweep / byAb13dd, 1.0, 1e-6) << "trial " << trial;
    }
}

TEST(PeakGain, UnstableSystemHasNoHinfNormButAnLinfNorm) {
    // 1/(s-1): |1/(jw-1)| peaks at 1 at DC.
    const auto sys = makeSystem(Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(hinfNorm(sys), std::invalid_argument);
    EXPECT_NEAR(linfNorm(sys).gain, 1.0, 1e-9);
    EXPECT_NEAR(peakGainBySweep(sys).gain, 1.0, 1e-12);
}

TEST(PeakGain, PoleOnImaginaryAxisIsAClearError) {
    const auto integrator = makeSystem(Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                       Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(hinfNorm(integrator), std::invalid_argument);
    EXPECT_THROW(linfNorm(integrator), std::domain_error);
    EXPECT_THROW(peakGainBySweep(integrator), std::domain_error);
}

// A stable, lightly damped pole pair at 1e-7 rad/s beside entries of 1e8 (as in a D-scaled plant):
// the response at omega = 0 is finite and exact, not a pole on the axis, and the sweep finds the
// resonance above it.
TEST(PeakGain, SlowStablePoleBesideLargeEntriesIsNoPoleOnTheAxis) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
    A << -1e-9, 1e-7, 0.0, -1e-7, -1e-9, 0.0, 0.0, 0.0, -1e8;
    const auto sys = makeSystem(A, Eigen::MatrixXd::Ones(3, 1), Eigen::MatrixXd::Ones(1, 3), Eigen::MatrixXd::Zero(1, 1));
    // G(0) = C (-A)^-1 B: the pair's block inverse summed, plus 1e-8 from the fast pole.
    const Eigen::Matrix2d pair = -A.topLeftCorner(2, 2);
    const double expected = pair.inverse().sum() + 1e-8;
    EXPECT_NEAR(FrequencyResponse(sys).at(0.0)(0, 0).real() / expected, 1.0, 1e-9);
    const PeakGain sweep = peakGainBySweep(sys);
    EXPECT_GT(sweep.gain, expected);
    EXPECT_NEAR(sweep.frequency, 1e-7, 1e-9);
}

TEST(PeakGain, DiscreteSystemIsRejected) {
    auto sys = secondOrder(1.0, 0.5);
    sys.sampleTime = 0.1;
    EXPECT_THROW(hinfNorm(sys), std::invalid_argument);
    EXPECT_THROW(peakGainBySweep(sys), std::invalid_argument);
}

TEST(SlicotCall, InfoCodesBecomeExceptionsNamingTheRoutine) {
    try {
        slicot::checkInfo("AB13DD", 4, {{4, "tolerance too small"}});
        FAIL() << "no exception";
    } catch (const slicot::SlicotError& e) {
        EXPECT_EQ(e.routine(), "AB13DD");
        EXPECT_EQ(e.info(), 4);
        EXPECT_NE(std::string(e.what()).find("tolerance too small"), std::string::npos);
    }
    EXPECT_THROW(slicot::checkInfo("SB10FD", -3, {}), slicot::SlicotError);
    EXPECT_NO_THROW(slicot::checkInfo("SB10FD", 0, {}));
}

}  // namespace
}  // namespace avcosim::robust
