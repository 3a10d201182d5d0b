// The avcosim command as a process: clear one-line errors with a non-zero exit code, and the
// CSV grid of `simulate`.
#include "tests/master/command_line.hpp"

#include "master/recorder/csv_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace avcosim::master {
namespace {

using testing::runAvcosim;
using testing::TempFolder;

const std::string kPlant = AVCOSIM_TEST_FMU_DIR "/ThreeCartPlant.fmu";
const std::string kController = AVCOSIM_TEST_FMU_DIR "/LtiController.fmu";

void expectOneLineError(const testing::CommandResult& r, const std::string& needle) {
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("avcosim: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
}

std::string twoUnitSystem(const std::string& plantSource, const std::string& inputName) {
    return R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="t">
  <ssd:System name="t">
    <ssd:Elements>
      <ssd:Component name="plant" source=")" + plantSource + R"("/>
      <ssd:Component name="controller" source=")" + kController + R"("/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="plant" startConnector="am2" endElement="controller" endConnector=")" +
           inputName + R"("/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>)";
}

TEST(Cli, SimulateWritesEveryOutputOnTheIntegerGridWithAShortLastStep) {
    TempFolder folder("cli_grid");
    const auto r = runAvcosim("simulate '" + kPlant + "' --stop-time 1 --step 0.3 --output grid.csv", folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "grid.csv");
    ASSERT_EQ(table.rows(), 5u);  // 0, 0.3, 0.6, 0.9, 1
    const auto& t = table.column("time");
    EXPECT_EQ(t.front(), 0.0);
    EXPECT_EQ(t[3], 3 * 0.3);
    EXPECT_EQ(t.back(), 1.0);
    EXPECT_EQ(table.names().front(), "time");
    // Every output of the plant, none of its inputs or parameters.
    EXPECT_EQ(table.names().size(), 1u + 13u);
    EXPECT_NO_THROW((void)table.column("am3"));
    EXPECT_THROW((void)table.column("u"), std::runtime_error);
}

TEST(Cli, SimulateTakesDefaultExperimentAndStartValues) {
    TempFolder folder("cli_defaults");
    // The plant's DefaultExperiment: 0 to 10 s, step 0.01 -> 1001 rows.
    const auto r = runAvcosim("simulate '" + kPlant + "' --start u=1 --start k=3 --record x3 --record fs "
                              "--output d.csv", folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "d.csv");
    EXPECT_EQ(table.rows(), 1001u);
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "x3", "fs"}));
    EXPECT_GT(table.column("fs").back(), 0.5);  // u = 1 through the actuator 1/(s/50+1)
}

TEST(Cli, UnknownStartNameIsAnError) {
    TempFolder folder("cli_start");
    const auto r = runAvcosim("simulate '" + kPlant + "' --stop-time 1 --step 0.1 --start nosuch=1", folder.path());
    expectOneLineError(r, "has no variable 'nosuch'");
}

TEST(Cli, MissingFmuIsAnError) {
    TempFolder folder("cli_missing");
    expectOneLineError(runAvcosim("simulate absent.fmu --stop-time 1 --step 0.1", folder.path()), "FMU not found");
    std::ofstream(folder.path() / "s.ssd") << twoUnitSystem(folder.path().string() + "/gone.fmu", "y1");
    expectOneLineError(runAvcosim("run s.ssd --stop-time 1 --step 0.1", folder.path()),
                       "component 'plant': FMU not found");
}

TEST(Cli, MalformedSsdIsAnError) {
    TempFolder folder("cli_malformed");
    std::ofstream(folder.path() / "bad.ssd") << "<ssd:SystemStructureDescription><ssd:System name=";
    expectOneLineError(runAvcosim("run bad.ssd --stop-time 1 --step 0.1", folder.path()), "malformed XML");
}

TEST(Cli, UnknownConnectorNamesComponentAndConnector) {
    TempFolder folder("cli_connector");
    std::ofstream(folder.path() / "s.ssd") << twoUnitSystem(kPlant, "y9");
    expectOneLineError(runAvcosim("run s.ssd --stop-time 1 --step 0.1", folder.path()),
                       "component 'controller' has no variable 'y9'");
}

TEST(Cli, UnitFailureNamesUnitCallAndTimeAndKeepsTheHeader) {
    TempFolder folder("cli_unit_error");
    const auto r = runAvcosim("simulate '" + kPlant + "' --stop-time 1 --step 0.1 --start structure=none.urdf "
                              "--output f.csv", folder.path());
    expectOneLineError(r, "fmi2ExitInitializationMode");
    EXPECT_NE(r.err.find("ThreeCartPlant"), std::string::npos);
    EXPECT_EQ(CsvTable::read(folder.path() / "f.csv").rows(), 0u);
}

TEST(Cli, StudyListAndUnknownStudy) {
    TempFolder folder("cli_study");
    const auto list = runAvcosim("study --list", folder.path());
    EXPECT_EQ(list.exitCode, 0);
    EXPECT_NE(list.out.find("closed_loop\n"), std::string::npos);
    expectOneLineError(runAvcosim("study nosuch", folder.path()), "known: closed_loop");
}

}  // namespace
}  // namespace avcosim::master
