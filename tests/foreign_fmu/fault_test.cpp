// The master under a unit's faults (units/faulty.c), as a process: whatever the unit does from
// t = 0.5 on (fmi2Discard, fmi2Error, fmi2Fatal, a crash, a call that never returns), avcosim
// stops with one line naming the instance, its model, the call and the time, exits non-zero and
// keeps in the CSV every row computed before the fault (t = 0, 0.1, ..., 0.5).
#include "tests/master/command_line.hpp"

#include "master/recorder/csv_table.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

namespace avcosim::master {
namespace {

using testing::runAvcosim;
using testing::TempFolder;

const std::string kFaulty = AVCOSIM_FOREIGN_FMU_DIR "/Faulty.fmu";
const std::string kDahlquist = AVCOSIM_FOREIGN_FMU_DIR "/Dahlquist.fmu";

// Steps of 0.1 s with the fault at 0.5 s: the step from 0.5 misbehaves, so the rows of
// t = 0 ... 0.5 were computed before it.
constexpr std::size_t kRowsBeforeTheFault = 6;

testing::CommandResult simulateFaulty(const TempFolder& folder, const std::string& fault, const std::string& extra = "") {
    return runAvcosim("simulate '" + kFaulty + "' --start fault=" + fault +
                          " --start faultTime=0.5 --stop-time 1 --step 0.1 --output f.csv " + extra,
                      folder.path());
}

// The error line avcosim writes holds `needle`.
void expectErrorLine(const std::string& err, const std::string& needle) {
    const auto start = err.find("avcosim: error: ");
    ASSERT_NE(start, std::string::npos) << err;
    EXPECT_NE(err.substr(start, err.find('\n', start) - start).find(needle), std::string::npos) << err;
}

// ... and is all that is on stderr (after a crash the shell adds a line of its own).
void expectOneLine(const std::string& err, const std::string& needle) {
    expectErrorLine(err, needle);
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "more than one line: " << err;
}

// Every row up to the fault, each with the unit's own time as y.
void expectRowsUpToTheFault(const std::filesystem::path& csv, const std::string& yColumn) {
    const auto table = CsvTable::read(csv);
    ASSERT_EQ(table.rows(), kRowsBeforeTheFault);
    const auto& t = table.column("time");
    const auto& y = table.column(yColumn);
    for (std::size_t n = 0; n < kRowsBeforeTheFault; ++n) {
        EXPECT_DOUBLE_EQ(t[n], 0.1 * static_cast<double>(n));
        EXPECT_DOUBLE_EQ(y[n], t[n]);
    }
}

TEST(UnitFaults, AUnitThatBehavesRunsToTheEnd) {
    TempFolder folder("fault_none");
    const auto r = simulateFaulty(folder, "none");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(CsvTable::read(folder.path() / "f.csv").rows(), 11u);
}

// The master's grid is fixed and it keeps no FMU state to go back to, so it does not redo the
// step shorter (FMI 2.0 §4.2.3 leaves that to the master): it stops, saying how far the unit got.
TEST(UnitFaults, DiscardStopsTheRunWithTheUnitsLastSuccessfulTime) {
    TempFolder folder("fault_discard");
    const auto r = simulateFaulty(folder, "discard");
    EXPECT_EQ(r.exitCode, 1);
    expectOneLine(r.err, "instance 'Faulty' (Faulty): fmi2DoStep returned fmi2Discard at t=0.500000 (it reached "
                         "t=0.550000): the master does not redo steps");
    EXPECT_NE(r.err.find("stopped half way through the step"), std::string::npos) << r.err;
    expectRowsUpToTheFault(folder.path() / "f.csv", "y");
}

TEST(UnitFaults, ErrorStopsTheRunNamingUnitCallAndTime) {
    TempFolder folder("fault_error");
    const auto r = simulateFaulty(folder, "error");
    EXPECT_EQ(r.exitCode, 1);
    expectOneLine(r.err, "instance 'Faulty' (Faulty): fmi2DoStep returned fmi2Error at t=0.500000");
    EXPECT_NE(r.err.find("failed on purpose (fault = error)"), std::string::npos) << r.err;
    expectRowsUpToTheFault(folder.path() / "f.csv", "y");
}

// After fmi2Fatal FMI 2.0 allows no further call, fmi2FreeInstance included: the unit aborts the
// process on any (so a master that made one would not exit with 1 and this message).
TEST(UnitFaults, FatalStopsTheRunAndTheUnitIsNotCalledAgain) {
    TempFolder folder("fault_fatal");
    const auto r = simulateFaulty(folder, "fatal");
    EXPECT_EQ(r.exitCode, 1);
    expectOneLine(r.err, "instance 'Faulty' (Faulty): fmi2DoStep returned fmi2Fatal at t=0.500000");
    EXPECT_EQ(r.err.find("called after fmi2Fatal"), std::string::npos) << r.err;
    expectRowsUpToTheFault(folder.path() / "f.csv", "y");
}

TEST(UnitFaults, ACrashInDoStepIsReportedAndTheRowsAreSaved) {
    TempFolder folder("fault_crash");
    const auto r = simulateFaulty(folder, "crash");
    EXPECT_EQ(r.exitCode, 128 + SIGSEGV) << "the crash's own exit status";
    expectErrorLine(r.err, "instance 'Faulty' (Faulty): fmi2DoStep crashed (SIGSEGV) at t=0.500000; every row "
                         "recorded before it is saved");
    expectRowsUpToTheFault(folder.path() / "f.csv", "y");
}

TEST(UnitFaults, ACallThatNeverReturnsEndsTheRunAfterTheTimeout) {
    TempFolder folder("fault_hang");
    const auto r = simulateFaulty(folder, "hang", "--timeout 0.5");
    EXPECT_EQ(r.exitCode, 1);
    expectOneLine(r.err, "instance 'Faulty' (Faulty): fmi2DoStep did not return within 0.5 s (--timeout) at "
                         "t=0.500000; every row recorded before it is saved");
    expectRowsUpToTheFault(folder.path() / "f.csv", "y");
}

TEST(UnitFaults, TheTimeoutMustBePositive) {
    TempFolder folder("fault_timeout_option");
    const auto r = simulateFaulty(folder, "none", "--timeout 0");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("--timeout"), std::string::npos) << r.err;
}

// In a system the line names the component that failed, not just its model.
TEST(UnitFaults, InASystemTheFaultyComponentIsNamed) {
    TempFolder folder("fault_system");
    std::ofstream(folder.path() / "s.ssd") << R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="s">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="healthy" source=")" + kDahlquist + R"("/>
      <ssd:Component name="broken" source=")" + kFaulty + R"(">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="fault"><ssv:Enumeration value="5"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
)";
    const auto r = runAvcosim("run s.ssd --stop-time 1 --step 0.1 --output s.csv", folder.path());
    EXPECT_EQ(r.exitCode, 128 + SIGSEGV);
    expectErrorLine(r.err, "instance 'broken' (Faulty): fmi2DoStep crashed (SIGSEGV) at t=0.500000");
    expectRowsUpToTheFault(folder.path() / "s.csv", "broken.y");
}

}  // namespace
}  // namespace avcosim::master
