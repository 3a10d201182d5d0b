// The two recorders as observers of a run, without units: the in-memory series holds what it
// was given, bit for bit, and the CSV observer writes the file CsvTable reads back.
#include "master/recorder/csv_file_observer.hpp"
#include "master/recorder/csv_table.hpp"
#include "master/recorder/time_series_recorder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace avcosim::master {
namespace {

const std::vector<std::string> kColumns{"plant.x2", "plant.fs"};

TEST(TimeSeriesRecorder, HoldsEveryPointByColumn) {
    TimeSeriesRecorder recorder;
    recorder.runStarting(kColumns, 3);
    for (int n = 0; n < 3; ++n)
        recorder.pointObserved(0.01 * n, std::array{1.0 / (n + 3.0), std::nextafter(double(n), 9.0)});
    recorder.runEnded();
    ASSERT_EQ(recorder.rows(), 3u);
    EXPECT_EQ(recorder.names(), kColumns);
    EXPECT_EQ(recorder.time()[2], 0.02);
    EXPECT_EQ(recorder.column("plant.x2")[1], 1.0 / 4.0);
    EXPECT_EQ(recorder.column("plant.fs")[2], std::nextafter(2.0, 9.0));
}

TEST(TimeSeriesRecorder, AnUnknownColumnNamesTheRecordedOnes) {
    TimeSeriesRecorder recorder;
    recorder.runStarting(kColumns, 1);
    try {
        (void)recorder.column("plant.x1");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("plant.x2, plant.fs"), std::string::npos) << e.what();
    }
    EXPECT_THROW(recorder.pointObserved(0.0, std::array{1.0}), std::logic_error);
}

TEST(TimeSeriesRecorder, ARunStartingAgainStartsAfresh) {
    TimeSeriesRecorder recorder;
    recorder.runStarting(kColumns, 2);
    recorder.pointObserved(0.0, std::array{1.0, 2.0});
    const std::vector<std::string> other{"d"};
    recorder.runStarting(other, 2);
    EXPECT_EQ(recorder.rows(), 0u);
    EXPECT_EQ(recorder.names(), other);
}

TEST(CsvFileObserver, WritesTheRunAsCsvTableReadsIt) {
    const auto file = std::filesystem::temp_directory_path() / ("avcosim_observer_" + std::to_string(::getpid()) + ".csv");
    CsvFileObserver csv(file);
    csv.runStarting(kColumns, 2);
    csv.pointObserved(0.0, std::array{0.1, -1.0 / 3.0});
    csv.pointObserved(0.5, std::array{6.02214076e23, 0.0});
    csv.runEnded();  // flushed: readable while the observer still holds the file
    const CsvTable table = CsvTable::read(file);
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "plant.x2", "plant.fs"}));
    ASSERT_EQ(table.rows(), 2u);
    EXPECT_EQ(table.column("plant.fs")[0], -1.0 / 3.0);
    EXPECT_EQ(table.column("plant.x2")[1], 6.02214076e23);
    std::filesystem::remove(file);
}

TEST(CsvFileObserver, AFileThatCannotBeCreatedFailsTheStart) {
    CsvFileObserver csv("/proc/avcosim_no_such_folder/run.csv");
    EXPECT_THROW(csv.runStarting(kColumns, 1), std::exception);
    EXPECT_NO_THROW(csv.runEnded());
}

}  // namespace
}  // namespace avcosim::master
