// `avcosim simulate` and `avcosim run` on the foreign FMUs, as a process: CSV against the closed
// form, a system joining a foreign FMU with one of the project's, the coupling offset of each
// algorithm, and algebraic loops told apart from ordering cycles.
#include "tests/master/command_line.hpp"

#include "master/recorder/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace avcosim::master {
namespace {

using testing::runAvcosim;
using testing::TempFolder;

const std::string kDahlquist = AVCOSIM_FOREIGN_FMU_DIR "/Dahlquist.fmu";
const std::string kStair = AVCOSIM_FOREIGN_FMU_DIR "/Stair.fmu";
const std::string kDisturbance = AVCOSIM_TEST_FMU_DIR "/DisturbanceSource.fmu";

// Ten RK4 substeps per 0.1 s step: the global error stays below 1e-9 for these runs.
constexpr double kRk4Tolerance = 1e-9;

struct Component {
    std::string name, source, parameters;  // parameters: <ssv:Parameter> elements
};
struct Connection {
    std::string from, output, to, input;
};

std::string ssd(const std::vector<Component>& components, const std::vector<Connection>& connections) {
    std::string text = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="foreign">
  <ssd:System name="foreign">
    <ssd:Elements>
)";
    for (const auto& c : components) {
        text += "      <ssd:Component name=\"" + c.name + "\" source=\"" + c.source + "\">";
        if (!c.parameters.empty())
            text += "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" "
                    "name=\"p\"><ssv:Parameters>" + c.parameters +
                    "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>";
        text += "</ssd:Component>\n";
    }
    text += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (const auto& k : connections)
        text += "      <ssd:Connection startElement=\"" + k.from + "\" startConnector=\"" + k.output + "\" endElement=\"" +
                k.to + "\" endConnector=\"" + k.input + "\"/>\n";
    return text + "    </ssd:Connections>\n  </ssd:System>\n</ssd:SystemStructureDescription>\n";
}

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The stair's counter at t (period p, start 0), and its level for a given input.
int counter(double t, double period, int sign) { return sign * static_cast<int>(std::floor(t / period + 1e-9)); }

TEST(ForeignCli, SimulateDahlquistMatchesTheClosedForm) {
    TempFolder folder("foreign_dahlquist");
    // Stop time and step from the FMU's DefaultExperiment (3 s, 0.1 s).
    const auto r = runAvcosim("simulate '" + kDahlquist + "' --start k=2 --output x.csv", folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "x.csv");
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "x"}));  // outputs only: der(x) is local
    ASSERT_EQ(table.rows(), 31u);
    const auto& t = table.column("time");
    const auto& x = table.column("x");
    EXPECT_EQ(t.back(), 3.0);
    for (std::size_t n = 0; n < t.size(); ++n) EXPECT_NEAR(x[n], std::exp(-2.0 * t[n]), kRk4Tolerance) << "t = " << t[n];
}

TEST(ForeignCli, SimulateRecordsStructuredNamesAndLocals) {
    TempFolder folder("foreign_structured");
    const auto r = runAvcosim("simulate '" + kDahlquist + "' --record 'der(x)' --record solver.substeps --output d.csv",
                              folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "d.csv");
    const auto& t = table.column("time");
    const auto& derivative = table.column("der(x)");
    for (std::size_t n = 0; n < t.size(); ++n) EXPECT_NEAR(derivative[n], -std::exp(-t[n]), kRk4Tolerance);
    EXPECT_EQ(table.column("solver.substeps").front(), 10.0);
}

TEST(ForeignCli, SimulateStairWithAnEnumerationByName) {
    TempFolder folder("foreign_stair");
    const auto r = runAvcosim("simulate '" + kStair +
                                  "' --start direction=down --start period=0.3 --stop-time 1 --step 0.1 --output s.csv",
                              folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "s.csv");
    EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "counter", "level[1]"}));
    const auto& t = table.column("time");
    ASSERT_EQ(t.size(), 11u);
    for (std::size_t n = 0; n < t.size(); ++n) {
        EXPECT_EQ(table.column("counter")[n], counter(t[n], 0.3, -1)) << "t = " << t[n];
        EXPECT_EQ(table.column("level[1]")[n], 0.25 * counter(t[n], 0.3, -1));
    }
    EXPECT_EQ(table.column("counter").back(), -3.0);
}

TEST(ForeignCli, AnUnknownEnumerationItemNamesTheItems) {
    TempFolder folder("foreign_enum_error");
    const auto r = runAvcosim("simulate '" + kStair + "' --start direction=sideways", folder.path());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("'sideways' for enumeration 'direction' is not one of its items (up, down)"), std::string::npos)
        << r.err;
}

// DisturbanceSource (a step of 0.5 at t = 0) -> Dahlquist.u, Dahlquist.x -> Stair.offset.u.
class MixedSystem : public ::testing::TestWithParam<std::string> {};

TEST_P(MixedSystem, JoinsAForeignFmuWithOursWithTheDocumentedCouplingOffset) {
    const std::string algorithm = GetParam();
    TempFolder folder("foreign_mixed_" + algorithm);
    write(folder.path() / "mixed.ssd",
          ssd({{"source", kDisturbance,
                R"(<ssv:Parameter name="kind"><ssv:String value="step"/></ssv:Parameter>)"
                R"(<ssv:Parameter name="stepAmplitude"><ssv:Real value="0.5"/></ssv:Parameter>)"},
               {"dahlquist", kDahlquist, ""},
               {"stair", kStair, R"(<ssv:Parameter name="direction"><ssv:Enumeration value="1"/></ssv:Parameter>)"}},
              {{"source", "d", "dahlquist", "u"}, {"dahlquist", "x", "stair", "offset.u"}}));
    const auto r = runAvcosim("run mixed.ssd --stop-time 2 --step 0.1 --algorithm " + algorithm + " --output m.csv",
                              folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = CsvTable::read(folder.path() / "m.csv");
    const auto& t = table.column("time");
    const auto& x = table.column("dahlquist.x");
    const auto& level = table.column("stair.level[1]");
    ASSERT_EQ(t.size(), 21u);
    // x' = -x + 0.5 from x(0) = 1: the step is on at t = 0 under either ordering.
    for (std::size_t n = 0; n < t.size(); ++n)
        EXPECT_NEAR(x[n], 0.5 + 0.5 * std::exp(-t[n]), kRk4Tolerance) << "t = " << t[n];
    // The stair passes its input straight through: Gauss-Seidel hands it x of the same point,
    // Jacobi x of the previous point. Point 0 shows the input's start value, 0.
    EXPECT_EQ(level[0], 0.0);
    for (std::size_t n = 1; n < t.size(); ++n) {
        const double input = algorithm == "gauss-seidel" ? x[n] : x[n - 1];
        EXPECT_DOUBLE_EQ(level[n], 0.25 * counter(t[n], 0.5, 1) + input) << "t = " << t[n];
    }
    EXPECT_EQ(r.err.find("algebraic loop"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, MixedSystem, ::testing::Values("jacobi", "gauss-seidel"));

TEST(ForeignCli, GaussSeidelReportsAnAlgebraicLoopAndWhereItIsDelayed) {
    TempFolder folder("foreign_loop");
    // Two stairs feeding each other through their feedthrough outputs.
    write(folder.path() / "loop.ssd", ssd({{"a", kStair, ""}, {"b", kStair, ""}},
                                          {{"a", "level[1]", "b", "offset.u"}, {"b", "level[1]", "a", "offset.u"}}));
    const auto r = runAvcosim("run loop.ssd --stop-time 1 --step 0.1 --algorithm gauss-seidel --output loop.csv",
                              folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string expected = "algebraic loop (direct feedthrough all round, from the units' ModelStructure): "
                                 "a.level[1] -> b.offset.u, b.level[1] -> a.offset.u. Gauss-Seidel does not iterate: "
                                 "it breaks the loop with a one-step delay at b.level[1] -> a.offset.u";
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    const std::string notes = slurp(folder.path() / "loop.notes.txt");
    EXPECT_NE(notes.find(expected), std::string::npos) << notes;
    EXPECT_NE(notes.find("stepping order: a b"), std::string::npos) << notes;

    // a steps first on b's previous level; b then takes a's new level.
    const auto table = CsvTable::read(folder.path() / "loop.csv");
    const auto& t = table.column("time");
    double a = 0.0, b = 0.0;
    for (std::size_t n = 1; n < t.size(); ++n) {
        const double own = 0.25 * counter(t[n], 0.5, 1);
        a = own + b;
        b = own + a;
        EXPECT_DOUBLE_EQ(table.column("a.level[1]")[n], a) << "t = " << t[n];
        EXPECT_DOUBLE_EQ(table.column("b.level[1]")[n], b) << "t = " << t[n];
    }
}

TEST(ForeignCli, JacobiSaysItDelaysEveryConnectionOfALoop) {
    TempFolder folder("foreign_loop_jacobi");
    write(folder.path() / "loop.ssd", ssd({{"a", kStair, ""}, {"b", kStair, ""}},
                                          {{"a", "level[1]", "b", "offset.u"}, {"b", "level[1]", "a", "offset.u"}}));
    const auto r = runAvcosim("run loop.ssd --stop-time 1 --step 0.1 --output loop.csv", folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("Jacobi never solves a loop within a communication point"), std::string::npos) << r.err;
}

TEST(ForeignCli, ACycleThroughAStateIsOnlyAnOrderingCycle) {
    TempFolder folder("foreign_cycle");
    // Dahlquist's x does not depend directly on u: the cycle is broken without an algebraic loop.
    write(folder.path() / "cycle.ssd", ssd({{"dahlquist", kDahlquist, ""}, {"stair", kStair, ""}},
                                           {{"dahlquist", "x", "stair", "offset.u"},
                                            {"stair", "level[1]", "dahlquist", "u"}}));
    const auto r = runAvcosim("run cycle.ssd --stop-time 1 --step 0.1 --algorithm gauss-seidel --output c.csv",
                              folder.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("ordering cycle dahlquist -> stair -> dahlquist"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no algebraic loop"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("algebraic loop ("), std::string::npos) << r.err;
}

}  // namespace
}  // namespace avcosim::master
