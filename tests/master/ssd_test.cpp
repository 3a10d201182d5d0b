#include "master/system/ssd_error.hpp"
#include "master/system/ssd_reader.hpp"
#include "master/system/ssd_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace avcosim::master {
namespace {

class Ssd : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("avcosim_ssd_test_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    std::filesystem::path write(const std::string& name, const std::string& text) {
        const auto file = folder_ / name;
        std::ofstream(file) << text;
        return file;
    }

    std::string errorOf(const std::filesystem::path& file) {
        try {
            readSystemDescription(file);
        } catch (const SsdError& e) {
            return e.what();
        }
        return "";
    }

    std::filesystem::path folder_;
};

// Another prefix for the SSD namespace on purpose: names are matched by their local part.
constexpr const char* kSmallSystem = R"(<?xml version="1.0"?>
<s:SystemStructureDescription xmlns:s="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="pair">
  <s:System name="pair">
    <s:ParameterBindings><s:ParameterBinding><s:ParameterValues>
      <ssv:ParameterSet version="1.0" name="top"><ssv:Parameters>
        <ssv:Parameter name="b.gain"><ssv:Real value="2.5"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </s:ParameterValues></s:ParameterBinding></s:ParameterBindings>
    <s:Elements>
      <s:Component name="a" source="units/A.fmu">
        <s:Connectors><s:Connector name="y" kind="output"><ssc:Real/></s:Connector></s:Connectors>
        <s:ParameterBindings><s:ParameterBinding><s:ParameterValues>
          <ssv:ParameterSet version="1.0" name="pa"><ssv:Parameters>
            <ssv:Parameter name="mode"><ssv:String value="fast"/></ssv:Parameter>
            <ssv:Parameter name="n"><ssv:Integer value="3"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </s:ParameterValues></s:ParameterBinding></s:ParameterBindings>
      </s:Component>
      <s:Component name="b" source="/abs/B.fmu"/>
    </s:Elements>
    <s:Connections>
      <s:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
    </s:Connections>
  </s:System>
  <s:DefaultExperiment startTime="0.5" stopTime="10"/>
</s:SystemStructureDescription>)";

TEST_F(Ssd, ReadsComponentsConnectionsParametersAndExperiment) {
    const auto d = readSystemDescription(write("pair.ssd", kSmallSystem));
    EXPECT_EQ(d.name, "pair");
    ASSERT_EQ(d.components.size(), 2u);
    const SsdComponent& a = d.components[0];
    EXPECT_EQ(d.sourcePath(a), folder_ / "units/A.fmu");
    EXPECT_EQ(d.sourcePath(d.components[1]), "/abs/B.fmu");
    ASSERT_EQ(a.connectors.size(), 1u);
    EXPECT_EQ(a.connectors[0].kind, ConnectorKind::Output);
    EXPECT_EQ(a.connectors[0].type, SsdType::Real);
    ASSERT_EQ(a.parameters.size(), 2u);
    EXPECT_EQ(a.parameters[0].type, SsdType::String);
    EXPECT_EQ(a.parameters[0].value, "fast");
    EXPECT_EQ(a.parameters[1].type, SsdType::Integer);
    // The system-level binding "b.gain" lands on component b as "gain".
    ASSERT_EQ(d.components[1].parameters.size(), 1u);
    EXPECT_EQ(d.components[1].parameters[0].name, "gain");
    EXPECT_EQ(d.components[1].parameters[0].value, "2.5");
    ASSERT_EQ(d.connections.size(), 1u);
    EXPECT_EQ(d.connections[0].text(), "a.y -> b.u");
    EXPECT_EQ(d.defaultExperiment.startTime, 0.5);
    EXPECT_EQ(d.defaultExperiment.stopTime, 10.0);
}

TEST_F(Ssd, WrittenFileReadsBackTheSame) {
    const auto original = readSystemDescription(write("pair.ssd", kSmallSystem));
    const auto copy = folder_ / "copy.ssd";
    writeSystemDescription(original, copy);
    const auto again = readSystemDescription(copy);
    ASSERT_EQ(again.components.size(), 2u);
    EXPECT_EQ(again.components[0].source, "units/A.fmu");
    EXPECT_EQ(again.components[0].parameters.size(), 2u);
    EXPECT_EQ(again.components[1].parameters[0].name, "gain");
    EXPECT_EQ(again.connections[0].text(), "a.y -> b.u");
    EXPECT_EQ(again.defaultExperiment.startTime, 0.5);
}

TEST_F(Ssd, ParameterSetFromAnSsvFile) {
    write("values.ssv", R"(<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
        version="1.0" name="v"><ssv:Parameters>
        <ssv:Parameter name="k"><ssv:Real value="4"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>)");
    const auto d = readSystemDescription(write("s.ssd", R"(<ssd:SystemStructureDescription
        xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="s">
        <ssd:System name="s"><ssd:Elements><ssd:Component name="c" source="c.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding source="values.ssv"/></ssd:ParameterBindings>
        </ssd:Component></ssd:Elements></ssd:System></ssd:SystemStructureDescription>)"));
    ASSERT_EQ(d.components[0].parameters.size(), 1u);
    EXPECT_EQ(d.components[0].parameters[0].value, "4");
}

TEST_F(Ssd, MalformedFilesGiveErrorsNamingFileAndCause) {
    EXPECT_NE(errorOf(folder_ / "absent.ssd").find("file not found"), std::string::npos);
    EXPECT_NE(errorOf(write("broken.ssd", "<ssd:SystemStructureDescription><ssd:System")).find("malformed XML"),
              std::string::npos);
    EXPECT_NE(errorOf(write("other.ssd", "<fmiModelDescription/>")).find("not an SSP System Structure"),
              std::string::npos);
    const std::string noSource = errorOf(write("nosource.ssd", R"(<SystemStructureDescription name="x">
        <System name="x"><Elements>
        <Component name="c"/></Elements></System></SystemStructureDescription>)"));
    EXPECT_NE(noSource.find("nosource.ssd:3"), std::string::npos) << noSource;
    EXPECT_NE(noSource.find("'source'"), std::string::npos) << noSource;
    const std::string systemConnector = errorOf(write("sysconn.ssd", R"(<SystemStructureDescription name="x">
        <System name="x"><Elements><Component name="c" source="c.fmu"/></Elements>
        <Connections><Connection startConnector="in" endElement="c" endConnector="u"/></Connections>
        </System></SystemStructureDescription>)"));
    EXPECT_NE(systemConnector.find("not supported"), std::string::npos) << systemConnector;
    const std::string badNumber = errorOf(write("badexp.ssd", R"(<SystemStructureDescription name="x">
        <System name="x"><Elements><Component name="c" source="c.fmu"/></Elements></System>
        <DefaultExperiment stopTime="ten"/></SystemStructureDescription>)"));
    EXPECT_NE(badNumber.find("not a number: 'ten'"), std::string::npos) << badNumber;
}

TEST(SsdExample, ShippedClosedLoopExampleParses) {
    const auto d = readSystemDescription(AVCOSIM_SYSTEMS_DIR "/closed_loop.ssd");
    EXPECT_EQ(d.components.size(), 3u);
    EXPECT_EQ(d.connections.size(), 4u);
    EXPECT_EQ(d.defaultExperiment.stopTime, 100.0);
}

}  // namespace
}  // namespace avcosim::master
