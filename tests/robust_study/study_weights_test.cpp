// The blocks of the robust study's design problem against Annex A's MATLAB lines, written here as
// literal transfer functions (tf(num, den) as the listing gives them) and compared by frequency
// response, so that a changed coefficient in core/robust_problem/study_weights.cpp shows here.
#include "core/lti/frequency_response.hpp"
#include "core/robust_problem/study_weights.hpp"

#include <gtest/gtest.h>

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace avcosim::robust_problem {
namespace {

using Complex = std::complex<double>;

// num and den in descending powers of s, as MATLAB's tf takes them.
Complex polynomialAt(const std::vector<double>& coefficients, Complex s) {
    Complex value = 0.0;
    for (const double c : coefficients) value = value * s + c;
    return value;
}

struct AnnexABlock {
    const char* matlab;  // the Annex A line
    std::function<lti::StateSpace()> block;
    double gain;
    std::vector<double> numerator, denominator;
};

class StudyWeight : public ::testing::TestWithParam<AnnexABlock> {};

TEST_P(StudyWeight, IsAnnexAsTransferFunction) {
    const AnnexABlock& a = GetParam();
    const lti::StateSpace w = a.block();
    ASSERT_EQ(w.inputs.size(), 1u);
    ASSERT_EQ(w.outputs.size(), 1u);
    for (const double omega : {0.0, 0.01, 0.15, 1.0, 2.0, 16.0, 50.0, 500.0, 1e4}) {
        const Complex s(0.0, omega);
        const Complex expected = a.gain * polynomialAt(a.numerator, s) / polynomialAt(a.denominator, s);
        const Complex got = lti::freqResponse(w, omega)(0, 0);
        EXPECT_NEAR(std::abs(got - expected), 0.0, 1e-12 * std::max(1.0, std::abs(expected)))
            << a.matlab << " at " << omega << " rad/s: " << got << " against " << expected;
    }
}

INSTANTIATE_TEST_SUITE_P(
    AnnexA, StudyWeight,
    ::testing::Values(
        AnnexABlock{"ActNom = tf(1,[1/50 1])", [] { return nominalActuator(); }, 1.0, {1.0}, {1.0 / 50.0, 1.0}},
        AnnexABlock{"Wunmod = 2.1*tf([1 0],[1 40])", [] { return unmodelledDynamicsWeight("a", "b"); }, 2.1,
                    {1.0, 0.0}, {1.0, 40.0}},
        AnnexABlock{"Wu = 15*tf([1 50],[1 500])", [] { return controlWeight(); }, 15.0, {1.0, 50.0}, {1.0, 500.0}},
        AnnexABlock{"Wdist = tf(0.25, [1 0.25])", [] { return disturbanceColouring(); }, 1.0, {0.25}, {1.0, 0.25}},
        AnnexABlock{"WP = 1/0.28 * tf([1 0.15],[1 16])", [] { return performanceWeight(); }, 1.0 / 0.28,
                    {1.0, 0.15}, {1.0, 16.0}},
        AnnexABlock{"Wacc3 = 1/70 * tf([1 20],[1 0.15])", [] { return accelerationWeight(); }, 1.0 / 70.0,
                    {1.0, 20.0}, {1.0, 0.15}}));

TEST(StudyBounds, AreAnnexAsLiteralValues) {
    EXPECT_EQ(kDelayUncertaintyBound, 0.4);     // deltaT = ultidyn('deltaT',[1,1],'bound',0.4)
    EXPECT_EQ(kActuatorUncertaintyBound, 0.35); // unc = ultidyn('unc',[1,1],'bound',0.35,...)
    EXPECT_EQ(kNoiseGainAm2, 0.001);            // wn1 = tf(0.001)
    EXPECT_EQ(kNoiseGainAm3, 0.05);             // wn2 = tf(0.05)
}

}  // namespace
}  // namespace avcosim::robust_problem
