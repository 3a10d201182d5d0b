// The description generated from ConformanceProbe's registration (linked into this test).
#include <gtest/gtest.h>

#include <tinyxml2.h>

#include "fmi/model_description.hpp"
#include "fmi/variable_rules.hpp"

namespace avcosim::fmi {
namespace {

std::string probeXml(FmiVersion version = FmiVersion::fmi2) {
    const auto unit = avcosimMakeUnit();
    double time = 0.0;
    return modelDescriptionXml(avcosimUnitInfo(), exposedVariables(*unit, version, time), version);
}

const tinyxml2::XMLElement* variableNamed(const tinyxml2::XMLElement* root, const std::string& name) {
    for (auto* v = root->FirstChildElement("ModelVariables")->FirstChildElement("ScalarVariable"); v;
         v = v->NextSiblingElement("ScalarVariable"))
        if (name == v->Attribute("name")) return v;
    return nullptr;
}

TEST(ModelDescription, VariablesCarryTheRegistration) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(probeXml().c_str()), tinyxml2::XML_SUCCESS);
    const auto* root = doc.RootElement();
    EXPECT_STREQ(root->Attribute("guid"), "{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}");
    EXPECT_STREQ(root->Attribute("generationTool"), "avcosim");
    EXPECT_STREQ(root->FirstChildElement("CoSimulation")->Attribute("modelIdentifier"), "ConformanceProbe");
    const auto* gain = variableNamed(root, "gain");
    ASSERT_NE(gain, nullptr);
    EXPECT_STREQ(gain->Attribute("valueReference"), "6");
    EXPECT_STREQ(gain->FirstChildElement("Real")->Attribute("start"), "2");
    const auto* y = variableNamed(root, "y");
    EXPECT_EQ(y->FirstChildElement("Real")->Attribute("start"), nullptr);  // calculated: no start
    EXPECT_STREQ(y->FirstChildElement("Real")->Attribute("unit"), "m");
    EXPECT_STREQ(variableNamed(root, "enabled")->FirstChildElement("Boolean")->Attribute("start"), "true");
    EXPECT_STREQ(variableNamed(root, "greetingFile")->FirstChildElement("String")->Attribute("start"), "greeting.txt");
    EXPECT_STREQ(variableNamed(root, "u")->FirstChildElement("Real")->Attribute("start"), "0");
}

TEST(ModelDescription, ModelStructureUsesOneBasedIndicesAndDependencies) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(probeXml().c_str()), tinyxml2::XML_SUCCESS);
    const auto* structure = doc.RootElement()->FirstChildElement("ModelStructure");
    std::vector<std::pair<std::string, std::string>> outputs;
    for (auto* u = structure->FirstChildElement("Outputs")->FirstChildElement("Unknown"); u; u = u->NextSiblingElement())
        outputs.emplace_back(u->Attribute("index"), u->Attribute("dependencies"));
    const std::vector<std::pair<std::string, std::string>> expected = {{"2", "1"}, {"3", ""}, {"4", ""}, {"5", ""}, {"6", ""}};
    EXPECT_EQ(outputs, expected);
    std::vector<std::string> initial;
    for (auto* u = structure->FirstChildElement("InitialUnknowns")->FirstChildElement("Unknown"); u; u = u->NextSiblingElement())
        initial.emplace_back(u->Attribute("index"));
    EXPECT_EQ(initial, (std::vector<std::string>{"2", "3", "4", "5", "6", "13"}));  // outputs + gainSquared
}

TEST(ModelDescription, Fmi3DescriptionOfTheSameRegistration) {
    tinyxml2::XMLDocument doc2, doc3;
    ASSERT_EQ(doc2.Parse(probeXml().c_str()), tinyxml2::XML_SUCCESS);
    ASSERT_EQ(doc3.Parse(probeXml(FmiVersion::fmi3).c_str()), tinyxml2::XML_SUCCESS);
    const auto* root = doc3.RootElement();
    EXPECT_STREQ(root->Attribute("fmiVersion"), "3.0");
    EXPECT_STREQ(root->Attribute("instantiationToken"), doc2.RootElement()->Attribute("guid"));
    EXPECT_STREQ(root->FirstChildElement("CoSimulation")->Attribute("hasEventMode"), "false");
    // Every variable of the unit keeps its name, type and value reference; "time" comes last.
    std::vector<std::string> fmi2, fmi3;
    for (auto* v = doc2.RootElement()->FirstChildElement("ModelVariables")->FirstChildElement(); v; v = v->NextSiblingElement())
        fmi2.push_back(std::string(v->Attribute("name")) + "/" + v->Attribute("valueReference") + "/" +
                       v->FirstChildElement()->Name());
    for (auto* v = root->FirstChildElement("ModelVariables")->FirstChildElement(); v; v = v->NextSiblingElement())
        fmi3.push_back(std::string(v->Attribute("name")) + "/" + v->Attribute("valueReference") + "/" + v->Name());
    ASSERT_EQ(fmi3.size(), fmi2.size() + 1);
    EXPECT_EQ(fmi3.back(), "time/13/Float64");
    EXPECT_EQ(fmi2[0], "u/0/Real");
    EXPECT_EQ(fmi3[0], "u/0/Float64");
    EXPECT_EQ(fmi3[4], "steps/4/Int32");
    const auto* time = root->FirstChildElement("ModelVariables")->LastChildElement();
    EXPECT_STREQ(time->Attribute("causality"), "independent");
    EXPECT_EQ(time->Attribute("start"), nullptr);
    const auto* file = root->FirstChildElement("ModelVariables")->FirstChildElement("String")->NextSiblingElement("String");
    EXPECT_STREQ(file->FirstChildElement("Start")->Attribute("value"), "greeting.txt");
    // ModelStructure names value references, not positions.
    const auto* output = root->FirstChildElement("ModelStructure")->FirstChildElement("Output");
    EXPECT_STREQ(output->Attribute("valueReference"), "1");
    EXPECT_STREQ(output->Attribute("dependencies"), "0");
    EXPECT_STREQ(root->FirstChildElement("ModelStructure")->LastChildElement("InitialUnknown")->Attribute("valueReference"),
                 "12");
}

TEST(ModelDescription, ComparisonIgnoresFormattingAndFindsRealDifferences) {
    const std::string generated = probeXml();
    EXPECT_TRUE(compareModelDescriptions(generated, generated).empty());
    std::string reformatted = generated;
    reformatted.replace(reformatted.find("start=\"2\""), 9, "start=\"2.0\"");
    EXPECT_TRUE(compareModelDescriptions(reformatted, generated).empty());
    std::string changed = generated;
    changed.replace(changed.find("valueReference=\"6\""), 18, "valueReference=\"60\"");
    changed.replace(changed.find("canSerializeFMUstate=\"true\""), 27, "canSerializeFMUstate=\"false\"");
    const auto differences = compareModelDescriptions(changed, generated);
    ASSERT_EQ(differences.size(), 2u);
    EXPECT_NE(differences[0].find("canSerializeFMUstate"), std::string::npos) << differences[0];
    EXPECT_NE(differences[1].find("ScalarVariable[gain]@valueReference"), std::string::npos) << differences[1];
    EXPECT_EQ(compareModelDescriptions("<broken", generated).size(), 1u);

    const std::string generated3 = probeXml(FmiVersion::fmi3);
    EXPECT_TRUE(compareModelDescriptions(generated3, generated3).empty());
    std::string dependency = generated3;
    dependency.replace(dependency.find("dependencies=\"0\""), 16, "dependencies=\"7\"");
    const auto found = compareModelDescriptions(dependency, generated3);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].find("Output[1]@dependencies"), std::string::npos) << found[0];
}

TEST(ModelDescription, IllegalRegistrationFailsGeneration) {
    UnitInfo info = avcosimUnitInfo();
    double member = 0;
    Registry registry;
    registry.real(member, {.name = "p", .causality = Causality::parameter, .variability = Variability::continuous});
    EXPECT_THROW(modelDescriptionXml(info, registry), UnitError);
}

}  // namespace
}  // namespace avcosim::fmi
