// A run through the packed units seen by several observers: the in-memory record is the CSV bit
// for bit, and a run stopped by a failing observer ends every observer with the points so far.
#include "master/recorder/csv_table.hpp"
#include "master/recorder/time_series_recorder.hpp"
#include "master/stepping/run_requests.hpp"

#include "tests/master/command_line.hpp"
#include "tests/master/driven_plant.hpp"

#include <gtest/gtest.h>

#include <array>

namespace avcosim::master {
namespace {

// Counts what it sees and fails at point `failAt`.
class FailingObserver final : public Observer {
public:
    explicit FailingObserver(std::int64_t failAt) : failAt_(failAt) {}
    void runStarting(std::span<const std::string>, std::int64_t points) override { points_ = points; }
    void pointObserved(double, std::span<const double>) override {
        if (++seen_ == failAt_) throw std::runtime_error("observer failed");
    }
    void runEnded() override { ++ended_; }
    std::int64_t points_ = 0, seen_ = 0, failAt_, ended_ = 0;
};

TEST(ObservedRun, TheInMemoryRecordIsTheCsvBitForBit) {
    testing::TempFolder folder("observed_run");
    TimeSeriesRecorder memory;
    const std::array<Observer*, 1> observers{&memory};
    const RunSummary summary = runSystem(testing::drivenPlant(2.0), {{std::nullopt, std::nullopt, 0.01}, Algorithm::Jacobi,
                                                         {"disturbance.d", "plant.x2", "plant.am2"}, folder.path() / "run.csv"},
                                         observers);
    const CsvTable csv = CsvTable::read(folder.path() / "run.csv");
    ASSERT_EQ(memory.rows(), 201u);
    EXPECT_EQ(summary.rows, 201);
    EXPECT_EQ(csv.column("time"), memory.time());
    for (const std::string column : {"disturbance.d", "plant.x2", "plant.am2"}) EXPECT_EQ(csv.column(column), memory.column(column));
    EXPECT_NE(memory.column("plant.x2").back(), 0.0);
}

TEST(ObservedRun, AFailingObserverStopsTheRunAndEveryObserverKeepsThePointsSoFar) {
    testing::TempFolder folder("observed_failure");
    TimeSeriesRecorder memory;
    FailingObserver failing(50);
    const std::array<Observer*, 2> observers{&memory, &failing};
    EXPECT_THROW(runSystem(testing::drivenPlant(2.0), {{std::nullopt, std::nullopt, 0.01}, Algorithm::GaussSeidel, {"plant.x2"},
                                           folder.path() / "run.csv"},
                           observers),
                 std::runtime_error);
    EXPECT_EQ(failing.points_, 201);
    EXPECT_EQ(failing.ended_, 1);
    // The CSV and the memory record see each point before the failing observer does.
    EXPECT_EQ(memory.rows(), 50u);
    EXPECT_EQ(CsvTable::read(folder.path() / "run.csv").rows(), 50u);
}

}  // namespace
}  // namespace avcosim::master
