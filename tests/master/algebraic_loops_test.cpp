// Algebraic loops from connections and feedthrough, without FMUs.
#include "master/stepping/algebraic_loops.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace avcosim::master {
namespace {

// Feedthrough as a set of (component, output, input).
using Feedthrough = std::set<std::tuple<std::size_t, std::size_t, std::size_t>>;

std::vector<AlgebraicLoop> loopsOf(const std::vector<VariableConnection>& connections, const Feedthrough& f) {
    return findAlgebraicLoops(connections, [&](std::size_t c, std::size_t out, std::size_t in) {
        return f.count({c, out, in}) > 0;
    });
}

// Two components, each with input 0 and output 1, in a ring.
const std::vector<VariableConnection> kRing{{0, 1, 1, 0}, {1, 1, 0, 0}};

TEST(AlgebraicLoops, ARingWithFeedthroughInBothUnitsIsALoop) {
    EXPECT_EQ(loopsOf(kRing, {{0, 1, 0}, {1, 1, 0}}), (std::vector<AlgebraicLoop>{{0, 1}}));
}

TEST(AlgebraicLoops, ARingThroughAStateIsNone) {
    EXPECT_TRUE(loopsOf(kRing, {{0, 1, 0}}).empty());
    EXPECT_TRUE(loopsOf(kRing, {}).empty());
}

TEST(AlgebraicLoops, FeedthroughFromAnotherInputDoesNotCloseTheLoop) {
    // Component 1's output 1 depends on its input 2, which no connection of the ring drives.
    EXPECT_TRUE(loopsOf(kRing, {{0, 1, 0}, {1, 1, 2}}).empty());
}

TEST(AlgebraicLoops, ASelfLoopAndTwoSeparateLoops) {
    const std::vector<VariableConnection> connections{
        {0, 1, 0, 0},                 // 0: component 0 feeds itself
        {1, 1, 2, 0}, {2, 1, 1, 0},   // 1, 2: ring of components 1 and 2
        {2, 3, 3, 0}};                // 3: a branch out of the ring, no loop
    const Feedthrough f{{0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {2, 3, 0}};
    EXPECT_EQ(loopsOf(connections, f), (std::vector<AlgebraicLoop>{{0}, {1, 2}}));
}

TEST(AlgebraicLoops, LoopsSharingAConnectionAreReportedAsOne) {
    // Component 0 feeds 1 and 2; both feed back into 0's input 0; all with feedthrough.
    const std::vector<VariableConnection> connections{{0, 1, 1, 0}, {0, 1, 2, 0}, {1, 1, 0, 0}, {2, 1, 0, 0}};
    const Feedthrough f{{0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
    EXPECT_EQ(loopsOf(connections, f), (std::vector<AlgebraicLoop>{{0, 1, 2, 3}}));
}

}  // namespace
}  // namespace avcosim::master
