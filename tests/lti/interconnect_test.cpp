#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/loop_closure.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include <complex>

namespace avcosim::lti {
namespace {

using cd = std::complex<double>;
const std::vector<double> kFrequencies{0.0, 0.7, 3.0, 20.0};

// r -> y of the loop u = r - y, y1 = 1/(s+1) u, y = 2/(s+3) y1: T(s) = 2 / (s^2 + 4 s + 5).
cd loopTransfer(double w) {
    const cd s(0.0, w);
    return 2.0 / (s * s + 4.0 * s + 5.0);
}

std::string errorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}

TEST(Connect, ClosesANamedFeedbackLoopAsComputedByHand) {
    const StateSpace G1 = tf({1}, {1, 1}, "u", "y1");
    const StateSpace G2 = tf({2}, {1, 3}, "y1", "y");
    const StateSpace loop = connect({G1, G2, sumblk("u = r - y")}, {"r"}, {"y", "u", "r"});
    EXPECT_EQ(loop.inputs, (std::vector<std::string>{"r"}));
    EXPECT_EQ(loop.outputs, (std::vector<std::string>{"y", "u", "r"}));
    ASSERT_EQ(loop.states(), 2);
    for (const double w : kFrequencies) {
        const Eigen::MatrixXcd G = freqResponse(loop, w);
        EXPECT_LT(std::abs(G(0, 0) - loopTransfer(w)), 1e-14) << "y at w = " << w;
        EXPECT_LT(std::abs(G(1, 0) - (1.0 - loopTransfer(w))), 1e-14) << "u at w = " << w;
        EXPECT_EQ(G(2, 0), cd(1.0)) << "r passes straight through";
    }
    // Poles of s^2 + 4 s + 5: -2 +- j.
    const Eigen::VectorXcd p = poles(loop);
    for (Eigen::Index i = 0; i < p.size(); ++i) EXPECT_NEAR(std::abs(p(i) - cd(-2.0, p(i).imag() > 0 ? 1.0 : -1.0)), 0, 1e-12);
}

TEST(Connect, PositionalSeriesAndFeedbackGiveTheSameLoop) {
    const StateSpace open = series(tf({1}, {1, 1}), tf({2}, {1, 3}));
    const StateSpace loop = feedback(open, staticGain(Eigen::MatrixXd::Identity(1, 1)));
    for (const double w : kFrequencies) EXPECT_LT(std::abs(freqResponse(loop, w)(0, 0) - loopTransfer(w)), 1e-14);
}

TEST(Connect, ParallelAddsResponses) {
    const StateSpace sum = parallel(tf({1}, {1, 1}), tf({2}, {1, 3}));
    for (const double w : kFrequencies) {
        const cd s(0.0, w);
        EXPECT_LT(std::abs(freqResponse(sum, w)(0, 0) - (1.0 / (s + 1.0) + 2.0 / (s + 3.0))), 1e-14);
    }
}

TEST(Connect, LowerLftClosesTheControlChannel) {
    // x' = -x + w + u, z = y = x, K: u = -k y  =>  w -> z is 1 / (s + 1 + k).
    const double k = 4.0;
    StateSpace P;
    P.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
    P.B = Eigen::MatrixXd::Ones(1, 2);
    P.C = Eigen::MatrixXd::Ones(2, 1);
    P.D = Eigen::MatrixXd::Zero(2, 2);
    P.inputs = {"w", "u"};
    P.outputs = {"z", "y"};
    const StateSpace closed = lowerLft(P, staticGain(Eigen::MatrixXd::Constant(1, 1, -k)), 1, 1);
    EXPECT_EQ(closed.inputs, (std::vector<std::string>{"w"}));
    EXPECT_EQ(closed.outputs, (std::vector<std::string>{"z"}));
    EXPECT_NEAR(closed.A(0, 0), -1.0 - k, 1e-15);
    EXPECT_LT(std::abs(freqResponse(closed, 2.0)(0, 0) - 1.0 / (cd(0.0, 2.0) + 1.0 + k)), 1e-15);
}

TEST(Connect, SolvesAWellPosedAlgebraicLoop) {
    // a = 0.5 b, b = r + a  =>  b = 2 r, a = r.
    const StateSpace half = staticGain(Eigen::MatrixXd::Constant(1, 1, 0.5), {"b"}, {"a"});
    const StateSpace sys = connect({half, sumblk("b = r + a")}, {"r"}, {"b", "a"});
    EXPECT_NEAR(sys.D(0, 0), 2.0, 1e-15);
    EXPECT_NEAR(sys.D(1, 0), 1.0, 1e-15);
}

TEST(Connect, NamesTheSignalsOfAnIllPosedLoop) {
    const StateSpace unit = staticGain(Eigen::MatrixXd::Identity(1, 1), {"b"}, {"a"});
    const StateSpace lag = tf({1}, {1, 1}, "a", "c");  // outside the loop
    const std::string message = errorOf([&] { connect({unit, sumblk("b = r + a"), lag}, {"r"}, {"c"}); });
    EXPECT_NE(message.find("algebraic loop through a, b "), std::string::npos) << message;
}

TEST(Connect, ReportsUnknownUndrivenAndDuplicateSignals) {
    const StateSpace G = tf({1}, {1, 1}, "u", "y");
    EXPECT_NE(errorOf([&] { connect({G}, {"r"}, {"y"}); }).find("input 'u' of block #0 is not driven"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { connect({G}, {"u"}, {"q"}); }).find("external output 'q'"), std::string::npos);
    EXPECT_NE(errorOf([&] { connect({G, tf({1}, {1, 2}, "u", "y")}, {"u"}, {"y"}); })
                  .find("signal 'y' is an output of block #0 and of block #1"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { connect({G}, {"u", "u"}, {"y"}); }).find("external input 'u' is listed twice"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { connect({G}, {"y"}, {"y"}); }).find("external input 'y' is also an output"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { connect({tf({1}, {1, 1})}, {}, {}); }).find("block #0 has unnamed inputs"),
              std::string::npos);
}

TEST(Connect, KeepsTheSampleTimeAndRefusesMixedTimeBases) {
    const double Ts = 0.01;
    const StateSpace discrete = tf({1}, {1, -0.5}, "e", "y", Ts);
    const StateSpace loop = connect({discrete, sumblk("e = r - y")}, {"r"}, {"y"});
    EXPECT_EQ(loop.sampleTime, Ts);
    EXPECT_NE(errorOf([&] { connect({discrete, tf({1}, {1, 1}, "y", "z")}, {"e"}, {"z"}); }).find("sample time"),
              std::string::npos);
}

TEST(SelectSignals, PicksNamedRowsAndColumnsInTheGivenOrder) {
    StateSpace sys = staticGain((Eigen::MatrixXd(2, 3) << 1, 2, 3, 4, 5, 6).finished(), {"a", "b", "c"}, {"x", "y"});
    const StateSpace sub = selectSignals(sys, {"y"}, {"c", "a"});
    EXPECT_EQ(sub.D, (Eigen::MatrixXd(1, 2) << 6, 4).finished());
    EXPECT_EQ(sub.inputs, (std::vector<std::string>{"c", "a"}));
    EXPECT_NE(errorOf([&] { selectSignals(sys, {"z"}, {"a"}); }).find("no output 'z'"), std::string::npos);
}

TEST(TransferFunction, ControllableCanonicalFormOfAProperFunction) {
    // (2 s^2 + 3 s + 4) / (2 s^2 + 2 s + 8) = 1 + (0.5 s - 2) / (s^2 + s + 4).
    const StateSpace sys = tf({2, 3, 4}, {2, 2, 8});
    EXPECT_EQ(sys.A, (Eigen::MatrixXd(2, 2) << -1, -4, 1, 0).finished());
    EXPECT_EQ(sys.B, (Eigen::MatrixXd(2, 1) << 1, 0).finished());
    EXPECT_EQ(sys.C, (Eigen::MatrixXd(1, 2) << 0.5, -2).finished());
    EXPECT_EQ(sys.D(0, 0), 1.0);
    EXPECT_THROW(tf({1, 0, 0}, {1, 1}), std::invalid_argument);
    EXPECT_THROW(tf({1}, {0, 0}), std::invalid_argument);
    EXPECT_EQ(tf({0, 0, 3}, {0, 2}).D(0, 0), 1.5);
}

}  // namespace
}  // namespace avcosim::lti
