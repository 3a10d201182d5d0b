#include "core/lti/sum_block.hpp"

#include <gtest/gtest.h>

namespace avcosim::lti {
namespace {

TEST(SumBlock, ParsesTheAnnexAForm) {
    const SumBlock sum = parseSumBlock("m1 = am2 + nu1");
    EXPECT_EQ(sum.output, "m1");
    ASSERT_EQ(sum.terms.size(), 2u);
    EXPECT_EQ(sum.terms[0].signal, "am2");
    EXPECT_EQ(sum.terms[0].sign, 1.0);
    EXPECT_EQ(sum.terms[1].signal, "nu1");
    EXPECT_EQ(sum.terms[1].sign, 1.0);
}

TEST(SumBlock, ParsesSignsAndTightSpacing) {
    const SumBlock sum = parseSumBlock("e=-y+r_ref-x.2");
    ASSERT_EQ(sum.terms.size(), 3u);
    EXPECT_EQ(sum.terms[0].sign, -1.0);
    EXPECT_EQ(sum.terms[1].signal, "r_ref");
    EXPECT_EQ(sum.terms[1].sign, 1.0);
    EXPECT_EQ(sum.terms[2].signal, "x.2");
    EXPECT_EQ(sum.terms[2].sign, -1.0);
}

TEST(SumBlock, BlockIsAStaticGainOfSigns) {
    const StateSpace block = sumblk("e = r - y");
    EXPECT_EQ(block.states(), 0);
    EXPECT_EQ(block.inputs, (std::vector<std::string>{"r", "y"}));
    EXPECT_EQ(block.outputs, (std::vector<std::string>{"e"}));
    EXPECT_EQ(block.D(0, 0), 1.0);
    EXPECT_EQ(block.D(0, 1), -1.0);
}

class BadSum : public testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadSum, IsRejectedSayingWhy) {
    const auto& [expression, fragment] = GetParam();
    try {
        parseSumBlock(expression);
        FAIL() << "accepted " << expression;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadSum,
                         testing::Values(std::pair{"= a + b", "expected the output signal name"},
                                         std::pair{"a b", "expected '='"},
                                         std::pair{"a = ", "expected a signal name"},
                                         std::pair{"a = b c", "expected '+' or '-'"},
                                         std::pair{"a = b + + c", "expected a signal name"},
                                         std::pair{"a = b + b", "'b' appears twice"},
                                         std::pair{"a = b - a", "both output and input"}));

}  // namespace
}  // namespace avcosim::lti
