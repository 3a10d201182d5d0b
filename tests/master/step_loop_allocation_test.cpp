// The master's step loop allocates nothing: from the first communication point to the last, with
// the CSV and the in-memory recorder observing, under either ordering. Counts operator new, and
// malloc calls from the statically linked master code (tests/allocation_counter). The units are
// the plant (exact map) and the disturbance source, whose steps allocate nothing themselves
// (tests/plant), so that a count here is the master's.
#include "master/recorder/time_series_recorder.hpp"
#include "master/stepping/run_requests.hpp"

#include "tests/allocation_counter/allocation_counter.hpp"
#include "tests/master/command_line.hpp"
#include "tests/master/driven_plant.hpp"

#include <gtest/gtest.h>

#include <array>

namespace avcosim::master {
namespace {

// Counts from its first point to its last; the last observer of the run, so that the span covers
// every step and what the observers before it do with every point after the first.
class AllocationCounter final : public Observer {
public:
    void runStarting(std::span<const std::string>, std::int64_t points) override { last_ = points - 1; }
    void pointObserved(double, std::span<const double>) override {
        if (seen_ == 0) avcosim::testing::startCountingAllocations();
        if (seen_ == last_) allocations_ = avcosim::testing::stopCountingAllocations();
        ++seen_;
    }
    void runEnded() override {}
    std::int64_t seen_ = 0, last_ = 0;
    long allocations_ = -1;
};

TEST(StepLoop, AllocatesNothingWithTheCsvAndTheInMemoryRecorder) {
    testing::TempFolder folder("step_loop_allocation");
    for (const Algorithm algorithm : {Algorithm::Jacobi, Algorithm::GaussSeidel}) {
        TimeSeriesRecorder memory;
        AllocationCounter counter;
        const std::array<Observer*, 2> observers{&memory, &counter};
        // 2000 steps: the CSV buffer fills and is written out several times on the way.
        const RunRequest request{{std::nullopt, std::nullopt, 0.01}, algorithm,
                                 {"disturbance.d", "plant.x2", "plant.am2", "plant.fs"}, folder.path() / "run.csv"};
        runSystem(testing::drivenPlant(20.0), request, observers);
        ASSERT_EQ(counter.seen_, 2001) << algorithmName(algorithm);
        EXPECT_EQ(counter.allocations_, 0) << algorithmName(algorithm);
    }
}

}  // namespace
}  // namespace avcosim::master
