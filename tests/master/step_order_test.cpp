#include "master/stepping/step_order.hpp"

#include <gtest/gtest.h>

namespace avcosim::master {
namespace {

using Sequence = std::vector<std::size_t>;

TEST(StepOrder, ChainStepsSourcesFirstWhateverTheElementOrder) {
    // 0 <- 1 <- 2
    const auto order = gaussSeidelOrder({"sink", "middle", "source"}, {{2, 1}, {1, 0}});
    EXPECT_EQ(order.sequence, (Sequence{2, 1, 0}));
    EXPECT_TRUE(order.brokenLinks.empty());
    EXPECT_TRUE(order.cycleReports.empty());
}

TEST(StepOrder, FeedbackLoopIsBrokenBeforeTheFirstElementOnIt) {
    // disturbance(0) -> plant(1) <-> controller(2)
    const std::vector<ComponentLink> links{{0, 1}, {1, 2}, {2, 1}};
    const auto order = gaussSeidelOrder({"disturbance", "plant", "controller"}, links);
    EXPECT_EQ(order.sequence, (Sequence{0, 1, 2}));
    ASSERT_EQ(order.brokenLinks, (Sequence{2}));
    ASSERT_EQ(order.cycleReports.size(), 1u);
    EXPECT_NE(order.cycleReports[0].find("plant -> controller -> plant"), std::string::npos)
        << order.cycleReports[0];
    EXPECT_NE(order.cycleReports[0].find("broken before plant"), std::string::npos);
}

TEST(StepOrder, ElementOrderDecidesWhereTheCycleBreaks) {
    const std::vector<ComponentLink> links{{0, 1}, {1, 0}};
    const auto order = gaussSeidelOrder({"controller", "plant"}, links);
    EXPECT_EQ(order.sequence, (Sequence{0, 1}));
    EXPECT_EQ(order.brokenLinks, (Sequence{1}));
}

TEST(StepOrder, DownstreamOfACycleWaitsForIt) {
    // 2 is fed by the cycle 0 <-> 1 and is first in nothing.
    const auto order = gaussSeidelOrder({"a", "b", "c"}, {{0, 2}, {0, 1}, {1, 0}});
    EXPECT_EQ(order.sequence, (Sequence{0, 1, 2}));
    EXPECT_EQ(order.brokenLinks, (Sequence{2}));
}

TEST(StepOrder, SelfLoopIsReported) {
    const auto order = gaussSeidelOrder({"a"}, {{0, 0}});
    EXPECT_EQ(order.sequence, (Sequence{0}));
    EXPECT_EQ(order.brokenLinks, (Sequence{0}));
    EXPECT_EQ(order.cycleReports.size(), 1u);
}

}  // namespace
}  // namespace avcosim::master
