#include "core/robust/uncertain_system.hpp"
#include "core/robust/frequency_response.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/sum_block.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

namespace avcosim::robust {
namespace {

using cd = std::complex<double>;

// Two unit carts between walls, three springs k and three dampers b; disturbance d on cart 1,
// actuator gain g on cart 2; outputs x1 and the acceleration of cart 2 (with its direct term).
lti::StateSpace twoCarts(const std::vector<double>& p) {
    const double k = p[0], b = p[1], g = p[2];
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 2);
    A.topRightCorner(2, 2).setIdentity();
    A.bottomLeftCorner(2, 2) << -2 * k, k, k, -2 * k;
    A.bottomRightCorner(2, 2) << -2 * b, b, b, -2 * b;
    B(2, 0) = 1.0;
    B(3, 1) = g;
    Eigen::MatrixXd C(2, 4), D = Eigen::MatrixXd::Zero(2, 2);
    C << 1, 0, 0, 0, A.row(3);
    D(1, 1) = g;
    lti::StateSpace s = testing::makeSystem(A, B, C, D);
    s.inputs = {"d", "up"};
    s.outputs = {"x1", "a2"};
    return s;
}

const std::vector<ParameterRange> kRanges{{"k", 2.0, 1.5, 2.5}, {"b", 0.01, 0.008, 0.012}, {"g", 1.0, 0.8, 1.2}};

// The carts with an input-multiplicative dynamic uncertainty on up: up = u + dT(0.5 u).
UncertainSystem cartsWithInputUncertainty() {
    const PulledOutParameters carts = pullOutParameters(twoCarts, kRanges);
    std::vector<std::string> inputs{"d", "u"}, outputs{"x1", "a2"};
    for (const auto& e : carts.parameters)
        for (int i = 1; i <= e.size; ++i) {
            inputs.push_back(deltaInputName(e.name, i));
            outputs.push_back(deltaOutputName(e.name, i));
        }
    inputs.push_back("dT_in1");
    outputs.push_back("dT_out1");
    const lti::StateSpace M = lti::connect(
        {carts.system, lti::sumblk("up = u + dT_in1"), lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.5), {"u"}, {"dT_out1"})},
        inputs, outputs);
    auto elements = carts.parameters;
    elements.push_back(complexBlock("dT", 1, 0.4));
    return UncertainSystem(M, elements);
}

void expectSameMatrices(const lti::StateSpace& a, const lti::StateSpace& b, double tolerance) {
    ASSERT_EQ(a.A.rows(), b.A.rows());
    ASSERT_EQ(a.B.cols(), b.B.cols());
    ASSERT_EQ(a.C.rows(), b.C.rows());
    EXPECT_LE((a.A - b.A).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LE((a.B - b.B).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LE((a.C - b.C).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LE((a.D - b.D).cwiseAbs().maxCoeff(), tolerance);
}

TEST(UncertainSystem, MultiplicityIsTheRankOfHowTheParameterEnters) {
    const PulledOutParameters carts = pullOutParameters(twoCarts, kRanges);
    ASSERT_EQ(carts.parameters.size(), 3u);
    // k and b fill a 2x2 block of A (and the a2 row copies one of its rows); g scales one column.
    EXPECT_EQ(carts.parameters[0].size, 2);
    EXPECT_EQ(carts.parameters[1].size, 2);
    EXPECT_EQ(carts.parameters[2].size, 1);
    EXPECT_EQ(carts.system.inputs.front(), "k_in1");
    EXPECT_EQ(carts.system.outputs.front(), "k_out1");
    EXPECT_EQ(carts.system.inputCount(), 5 + 2);
}

TEST(UncertainSystem, SubstitutingParameterValuesGivesTheModelBuiltWithThem) {
    const PulledOutParameters carts = pullOutParameters(twoCarts, kRanges);
    const UncertainSystem u(carts.system, carts.parameters);
    for (const std::vector<double>& p : {std::vector<double>{1.7, 0.011, 0.9}, {2.5, 0.008, 1.2}, {1.5, 0.012, 0.8}}) {
        const lti::StateSpace substituted = u.substitute({{"k", p[0]}, {"b", p[1]}, {"g", p[2]}});
        expectSameMatrices(substituted, twoCarts(p), 1e-12);
        EXPECT_EQ(substituted.inputs, twoCarts(p).inputs);
        EXPECT_EQ(substituted.outputs, twoCarts(p).outputs);
    }
}

TEST(UncertainSystem, NominalIsTheDeltaZeroSystem) {
    const UncertainSystem u = cartsWithInputUncertainty();
    const lti::StateSpace nominal = u.nominal();
    const lti::StateSpace& M = u.lft();
    const Eigen::Index d = u.deltaChannels();
    EXPECT_EQ(d, 2 + 2 + 1 + 1);
    lti::StateSpace m22 = nominal;
    m22.B = M.B.rightCols(M.inputCount() - d);
    m22.C = M.C.bottomRows(M.outputCount() - d);
    m22.D = M.D.bottomRightCorner(M.outputCount() - d, M.inputCount() - d);
    expectSameMatrices(nominal, m22, 1e-14);
    expectSameMatrices(nominal, twoCarts({2.0, 0.01, 1.0}), 1e-12);
}

TEST(UncertainSystem, DynamicBlockMultipliesTheInputAtEveryFrequency) {
    const UncertainSystem u = cartsWithInputUncertainty();
    // dT(s) = 0.3 (2 - s)/(s + 2): the plant's u column is scaled by 1 + 0.5 dT(jw).
    const lti::StateSpace dT = lti::series(lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.3)),
                                           testing::makeSystem(Eigen::MatrixXd::Constant(1, 1, -2.0),
                                                               Eigen::MatrixXd::Constant(1, 1, 4.0),
                                                               Eigen::MatrixXd::Ones(1, 1), -Eigen::MatrixXd::Ones(1, 1)));
    const lti::StateSpace plant = u.substitute({{"k", 2.2}, {"b", 0.009}, {"g", 1.1}, {"dT", dT}});
    const FrequencyResponse perturbed(plant), direct(twoCarts({2.2, 0.009, 1.1}));
    for (const double w : {0.3, 1.0, 1.7, 5.0}) {
        const cd allPass = 0.3 * (2.0 - cd(0, w)) / (2.0 + cd(0, w));
        Eigen::MatrixXcd expected = direct.at(w);
        expected.col(1) *= 1.0 + 0.5 * allPass;
        EXPECT_LE((perturbed.at(w) - expected).norm(), 1e-10 * expected.norm()) << "omega " << w;
    }
}

TEST(UncertainSystem, BlockStructureFollowsTheElements) {
    const UncertainSystem u = cartsWithInputUncertainty();
    const BlockStructure blocks = u.blockStructure();
    ASSERT_EQ(blocks.size(), 4u);
    EXPECT_EQ(blocks[0].kind, BlockKind::RepeatedReal);
    EXPECT_EQ(blocks[0].size, 2);
    EXPECT_EQ(blocks[2].size, 1);
    EXPECT_EQ(blocks[3].kind, BlockKind::ComplexFull);
    const BlockStructure withPerformance = u.blockStructure(true);
    ASSERT_EQ(withPerformance.size(), 5u);
    EXPECT_EQ(withPerformance.back().kind, BlockKind::ComplexFull);
    EXPECT_EQ(withPerformance.back().size, 2);
}

TEST(UncertainSystem, SamplesStayInTheSet) {
    const UncertainSystem u = cartsWithInputUncertainty();
    const auto samples = u.sampleValues(7, 40);
    ASSERT_EQ(samples.size(), 40u);
    for (const auto& values : samples) {
        const double k = std::get<double>(values.at("k"));
        EXPECT_GE(k, 1.5);
        EXPECT_LE(k, 2.5);
        const auto& dT = std::get<lti::StateSpace>(values.at("dT"));
        EXPECT_LE(hinfNorm(dT).gain, 0.4 * (1 + 1e-9));
        EXPECT_TRUE(lti::isStable(u.substitute(values)));
    }
    EXPECT_EQ(u.sample(7, 3).size(), 3u);
    EXPECT_NE(std::get<double>(u.sampleValues(7, 1)[0].at("k")), std::get<double>(u.sampleValues(8, 1)[0].at("k")));
}

TEST(UncertainSystem, ClosingTheLoopCommutesWithSubstitution) {
    const UncertainSystem u = cartsWithInputUncertainty();
    // u = -0.5 a2: one measurement (the last output), one control (the last input).
    const lti::StateSpace K = lti::staticGain(Eigen::MatrixXd::Constant(1, 1, -0.5));
    const UncertainSystem closed = u.closeLoop(K, 1, 1);
    EXPECT_EQ(closed.deltaChannels(), u.deltaChannels());
    const UncertainValues values = u.sampleValues(3, 1).front();
    const FrequencyResponse a(closed.substitute(values)), b(lti::lowerLft(u.substitute(values), K, 1, 1));
    for (const double w : {0.1, 1.4, 3.0}) EXPECT_LE((a.at(w) - b.at(w)).norm(), 1e-10 * (1 + b.at(w).norm()));
}

TEST(UncertainSystem, ErrorsAreExplained) {
    auto product = [](const std::vector<double>& p) { return twoCarts({p[0] * p[1], 0.01, 1.0}); };
    EXPECT_THROW(pullOutParameters(product, {{"k", 2.0, 1.5, 2.5}, {"c", 1.0, 0.5, 1.5}}), std::invalid_argument);
    auto square = [](const std::vector<double>& p) { return twoCarts({p[0] * p[0], 0.01, 1.0}); };
    EXPECT_THROW(pullOutParameters(square, {{"k", 2.0, 1.5, 2.5}}), std::invalid_argument);
    auto constant = [](const std::vector<double>&) { return twoCarts({2.0, 0.01, 1.0}); };
    EXPECT_THROW(pullOutParameters(constant, {{"k", 2.0, 1.5, 2.5}}), std::invalid_argument);
    EXPECT_THROW(pullOutParameters(twoCarts, {{"k", 3.0, 1.5, 2.5}, {"b", 0.01, 0.008, 0.012}, {"g", 1, 0.8, 1.2}}),
                 std::invalid_argument);

    const PulledOutParameters carts = pullOutParameters(twoCarts, kRanges);
    auto elements = carts.parameters;
    elements.push_back(complexBlock("missing", 1, 1.0));
    EXPECT_THROW(UncertainSystem(carts.system, elements), std::invalid_argument);
    EXPECT_THROW(complexBlock("x", 1, -1.0), std::invalid_argument);

    const UncertainSystem u = cartsWithInputUncertainty();
    const lti::StateSpace zero = lti::staticGain(Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(u.substitute({{"k", 2.0}, {"b", 0.01}, {"g", 1.0}}), std::invalid_argument);  // dT missing
    EXPECT_THROW(u.substitute({{"k", zero}, {"b", 0.01}, {"g", 1.0}, {"dT", zero}}), std::invalid_argument);
    EXPECT_THROW(u.substitute({{"k", 2.0}, {"b", 0.01}, {"g", 1.0}, {"dT", 0.1}}), std::invalid_argument);
    EXPECT_THROW(u.substitute({{"k", 2.0}, {"b", 0.01}, {"g", 1.0}, {"dT", zero}, {"q", 1.0}}), std::invalid_argument);
    const lti::StateSpace unstable = testing::makeSystem(Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                                         Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    EXPECT_THROW(u.substitute({{"k", 2.0}, {"b", 0.01}, {"g", 1.0}, {"dT", unstable}}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
