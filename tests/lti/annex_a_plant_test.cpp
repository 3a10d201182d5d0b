// The generalized plant of the study's Annex A built with connect/sumblk, checked channel by
// channel against products of the blocks' own frequency responses.
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"

#include <gtest/gtest.h>

namespace avcosim::lti {
namespace {

// Nominal three-cart plant (m = 1, k = 2, b = 0.01): inputs fs (cart 3), ds (cart 1); outputs
// xm2, am2, am3.
StateSpace nominalPlant() {
    const double k = 2.0, b = 0.01;
    Eigen::MatrixXd K(3, 3), Bd(3, 3);
    K << -2 * k, k, 0, k, -2 * k, k, 0, k, -2 * k;
    Bd << -2 * b, b, 0, b, -2 * b, b, 0, b, -2 * b;
    StateSpace p;
    p.A = Eigen::MatrixXd::Zero(6, 6);
    p.A.topRightCorner(3, 3).setIdentity();
    p.A.bottomLeftCorner(3, 3) = K;
    p.A.bottomRightCorner(3, 3) = Bd;
    p.B = Eigen::MatrixXd::Zero(6, 2);
    p.B(5, 0) = 1.0;  // fs on cart 3
    p.B(3, 1) = 1.0;  // ds on cart 1
    p.C = Eigen::MatrixXd::Zero(3, 6);
    p.C(0, 1) = 1.0;
    p.C.row(1) = p.A.row(4);
    p.C.row(2) = p.A.row(5);
    p.D = Eigen::MatrixXd::Zero(3, 2);
    p.inputs = {"fs", "ds"};
    p.outputs = {"xm2", "am2", "am3"};
    return p;
}

TEST(AnnexA, GeneralizedPlantMatchesTheBlocksChannelByChannel) {
    const StateSpace planta = selectSignals(nominalPlant(), {"am2", "am3"}, {"fs", "ds"});
    const StateSpace act = tf({1}, {1.0 / 50, 1}, "u", "fs");
    const StateSpace wp = tf({1 / 0.28, 0.15 / 0.28}, {1, 16}, "am2", "e2");
    const StateSpace wacc3 = tf({1 / 70.0, 20 / 70.0}, {1, 0.15}, "am3", "e3");
    const StateSpace wu = tf({15, 15 * 50}, {1, 500}, "u", "e1");
    const StateSpace wdist = tf({0.25}, {1, 0.25}, "dist", "ds");
    const StateSpace wn1 = staticGain(Eigen::MatrixXd::Constant(1, 1, 0.001), {"noise"}, {"nu1"});
    const StateSpace wn2 = staticGain(Eigen::MatrixXd::Constant(1, 1, 0.05), {"noise"}, {"nu2"});
    const StateSpace plantaic = connect({planta, act, wp, wacc3, wu, wdist, wn1, wn2, sumblk("m1 = am2 + nu1"),
                                         sumblk("m2 = am3 + nu2")},
                                        {"dist", "noise", "u"}, {"e1", "e2", "e3", "m1", "m2"});
    ASSERT_EQ(plantaic.states(), 11);
    ASSERT_EQ(plantaic.outputs, (std::vector<std::string>{"e1", "e2", "e3", "m1", "m2"}));

    for (const double w : {0.3, 1.4, 7.0}) {
        const Eigen::MatrixXcd G = freqResponse(plantaic, w);
        const Eigen::MatrixXcd P = freqResponse(planta, w);  // rows am2, am3; columns fs, ds
        const auto one = [w](const StateSpace& s) { return freqResponse(s, w)(0, 0); };
        const double tol = 1e-12 * (1.0 + G.norm());
        EXPECT_LT(std::abs(G(1, 0) - one(wp) * P(0, 1) * one(wdist)), tol) << "dist -> e2 at " << w;
        EXPECT_LT(std::abs(G(2, 2) - one(wacc3) * P(1, 0) * one(act)), tol) << "u -> e3 at " << w;
        EXPECT_LT(std::abs(G(0, 2) - one(wu)), tol) << "u -> e1 at " << w;
        EXPECT_LT(std::abs(G(3, 1) - 0.001), tol) << "noise -> m1";
        EXPECT_LT(std::abs(G(4, 1) - 0.05), tol) << "noise -> m2";
        EXPECT_LT(std::abs(G(0, 0)), tol) << "dist does not reach e1";
    }
}

}  // namespace
}  // namespace avcosim::lti
