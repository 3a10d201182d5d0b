#include "core/robust/parallel_for.hpp"
#include "core/robust/mu_analysis.hpp"
#include "core/robust/mu_upper_bound.hpp"
#include "core/robust/frequency_response.hpp"
#include "tests/robust/bit_identical.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace avcosim::robust {
namespace {

TEST(ParallelFor, CallsEachIndexExactlyOnce) {
    for (const std::size_t count : {0u, 1u, 7u, 1000u}) {
        std::vector<std::atomic<int>> calls(count);
        parallelFor(count, [&](std::size_t i) { ++calls[i]; });
        for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i << " of " << count;
    }
}

TEST(ParallelFor, RethrowsTheFailureOfTheLowestIndexAfterAllWorkRan) {
    std::atomic<int> done{0};
    try {
        parallelFor(50, [&](std::size_t i) {
            ++done;
            if (i == 13 || i == 40) throw std::runtime_error("index " + std::to_string(i));
        });
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "index 13");
    }
    EXPECT_EQ(done.load(), 50);
}

// The distinct threads that ran the work, with `threads` set.
std::size_t threadsUsed(std::size_t threads) {
    const testing::ThreadCount count(threads);
    std::mutex guard;
    std::set<std::thread::id> ids;
    parallelFor(40, [&](std::size_t) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // long enough for every thread to take some
        const std::lock_guard<std::mutex> lock(guard);
        ids.insert(std::this_thread::get_id());
    });
    return ids.size();
}

TEST(ParallelFor, RunsOnTheThreadsSet) {
    EXPECT_EQ(threadsUsed(1), 1u);
    const std::size_t three = threadsUsed(3);
    EXPECT_GE(three, 2u);  // the caller and at least one more (three unless one thread took every index)
    EXPECT_LE(three, 3u);
    EXPECT_EQ(parallelThreads(), parallelThreads());  // back to the default, which stays
    const testing::ThreadCount count(5);
    EXPECT_EQ(parallelThreads(), 5u);
}

TEST(ParallelFor, MuSweepMatchesOneFrequencyAtATime) {
    // Mixed structure on a 3-state, 3-channel system: each point of the (parallel) sweep must be
    // the bound of that frequency alone, in grid order.
    Eigen::MatrixXd A(3, 3), B(3, 3), C(3, 3);
    A << -1, 2, 0, -2, -1, 1, 0, -1, -3;
    B << 1, 0, 0.5, 0, 1, 0, 0.3, 0, 1;
    C << 1, 0.2, 0, 0, 1, 0.4, 0.1, 0, 1;
    const auto M = testing::makeSystem(A, B, C, Eigen::MatrixXd::Zero(3, 3));
    const BlockStructure blocks{{BlockKind::RepeatedReal, 1}, {BlockKind::ComplexFull, 2}};
    std::vector<double> grid;
    for (int i = 0; i < 60; ++i) grid.push_back(0.01 * std::pow(10.0, i / 15.0));
    // Four threads, whatever the machine: AB13MD on several threads at once gives the bits it gives
    // alone (it keeps no static state).
    const testing::ThreadCount count(4);
    const MuAnalysis sweep = muAnalysis(M, blocks, grid, false);
    const FrequencyResponse response(M);
    ASSERT_EQ(sweep.points.size(), grid.size());
    double peak = 0.0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        EXPECT_EQ(sweep.points[i].frequency, grid[i]);
        const double alone = muUpperBound(response.at(grid[i]), blocks).bound;
        EXPECT_TRUE(testing::sameBits(sweep.points[i].upper, alone)) << sweep.points[i].upper << " / " << alone << " at " << grid[i];
        peak = std::max(peak, alone);
    }
    EXPECT_TRUE(testing::sameBits(sweep.peakUpper, peak));
}

}  // namespace
}  // namespace avcosim::robust
