#include "master/recorder/csv_recorder.hpp"
#include "master/recorder/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace avcosim::master {
namespace {

std::filesystem::path tempFile(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("avcosim_csv_test_" + std::to_string(::getpid()) + name);
}

TEST(Csv, ValuesRoundTripBitForBit) {
    const auto file = tempFile("roundtrip.csv");
    const double awkward[] = {0.1, -1.0 / 3.0, 6.02214076e23};
    {
        CsvRecorder rec(file, {"a", "b", "c"});
        rec.writeRow(0.0, awkward);
        rec.writeRow(std::nextafter(1.0, 2.0), awkward);
    }
    const auto table = CsvTable::read(file);
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "a", "b", "c"}));
    ASSERT_EQ(table.rows(), 2u);
    EXPECT_EQ(table.column("b")[1], -1.0 / 3.0);
    EXPECT_EQ(table.column("time")[1], std::nextafter(1.0, 2.0));
    std::filesystem::remove(file);
}

TEST(Csv, StructuredNamesWithCommasAndQuotesAreQuoted) {
    const auto file = tempFile("quoted.csv");
    const double values[] = {1.0, 2.0, 3.0};
    {
        CsvRecorder rec(file, {"a.b[1,2]", "say \"hi\"", "der(x)"});
        rec.writeRow(0.0, values);
    }
    std::ifstream in(file);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "time,\"a.b[1,2]\",\"say \"\"hi\"\"\",der(x)");
    const auto table = CsvTable::read(file);
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "a.b[1,2]", "say \"hi\"", "der(x)"}));
    EXPECT_EQ(table.column("a.b[1,2]")[0], 1.0);
    std::filesystem::remove(file);
}

TEST(Csv, FlushedRowsAreOnDiskWhileTheRecorderIsOpen) {
    const auto file = tempFile("flush.csv");
    CsvRecorder rec(file, {"x"});
    const double one[] = {1.0};
    rec.writeRow(0.0, one);
    rec.flush();
    EXPECT_EQ(CsvTable::read(file).rows(), 1u);
    std::filesystem::remove(file);
}

TEST(Csv, WrongRowLengthAndUnknownColumnAreErrors) {
    const auto file = tempFile("bad.csv");
    {
        std::ofstream out(file);
        out << "time,x\n0,1\n0.1\n";
    }
    EXPECT_THROW(CsvTable::read(file), std::runtime_error);
    {
        std::ofstream out(file);
        out << "time,x\n0,1\n";
    }
    try {
        (void)CsvTable::read(file).column("y");
        FAIL() << "no error for an unknown column";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("columns: time, x"), std::string::npos) << e.what();
    }
    CsvRecorder rec(file, {"x"});
    const double two[] = {1.0, 2.0};
    EXPECT_THROW(rec.writeRow(0.0, two), std::logic_error);
    std::filesystem::remove(file);
}

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// What a crash handler saves: every whole row written so far, none flushed yet, and no part of
// a record not yet committed.
TEST(Csv, ACrashSavesEveryWholeRowButNoPartOfAnUnfinishedOne) {
    const auto rows = tempFile("crash_rows.csv");
    const auto partial = tempFile("crash_partial.txt");
    {
        CsvRecorder rec(rows, {"x"});
        const double x[] = {0.5};
        for (int n = 0; n < 3; ++n) rec.writeRow(0.1 * n, x);
        CrashSafeFile unfinished(partial, 64);
        unfinished.append("whole\n");
        unfinished.commit();
        unfinished.append("half of a rec");
        EXPECT_EQ(std::filesystem::file_size(rows), 0u) << "rows were written before the crash";
        CrashSafeFile::saveAllCommitted();
        EXPECT_EQ(slurp(rows), "time,x\n0,0.5\n0.10000000000000001,0.5\n0.20000000000000001,0.5\n");
        EXPECT_EQ(slurp(partial), "whole\n");
        // (A process that saved its files ends there; these go on to write their rows again.)
    }
    std::filesystem::remove(rows);
    std::filesystem::remove(partial);
}

TEST(Csv, ManyRowsGoOutInBuffersAndAllArrive) {
    const auto file = tempFile("many.csv");
    const double values[] = {-1.2345678901234567e-308, 1e300};
    {
        CsvRecorder rec(file, {"a", "b"});
        for (int n = 0; n < 20000; ++n) rec.writeRow(n, values);
    }
    const auto table = CsvTable::read(file);
    ASSERT_EQ(table.rows(), 20000u);
    EXPECT_EQ(table.column("time").back(), 19999.0);
    EXPECT_EQ(table.column("a").back(), -1.2345678901234567e-308);
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace avcosim::master
