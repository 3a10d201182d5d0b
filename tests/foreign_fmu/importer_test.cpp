// The importer on FMUs it did not make: hand-written C and descriptions in other tools' style
// (type definitions, both interfaces, structured names, per-type value references, defaults
// left out, memory callbacks used, optional functions answering fmi2Error).
#include <gtest/gtest.h>

#include <cmath>

#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"

namespace avcosim::importer {
namespace {

std::shared_ptr<Fmu> foreign(const std::string& name) {
    return Fmu::load(std::string(AVCOSIM_FOREIGN_FMU_DIR) + "/" + name + ".fmu");
}

std::size_t indexOf(const ModelDescription& md, const std::string& name) {
    return static_cast<std::size_t>(&md.at(name) - md.variables.data());
}

TEST(ForeignImporter, ReadsTypesDefaultsDerivativesAndDependencies) {
    const auto fmu = foreign("Dahlquist");
    const ModelDescription& md = fmu->description();
    EXPECT_EQ(md.modelName, "Tests.Dahlquist");
    EXPECT_EQ(md.modelIdentifier, "Dahlquist");
    EXPECT_EQ(md.variableNamingConvention, "structured");
    EXPECT_FALSE(md.canGetAndSetFMUstate);
    EXPECT_EQ(md.tolerance, 1e-6);
    // The unit comes from the SimpleType the variable declares.
    EXPECT_EQ(md.at("k").declaredType, "Modelica.SIunits.Frequency");
    EXPECT_EQ(md.at("k").unit, "1/s");
    EXPECT_EQ(md.at("k").initial, "exact");
    // Attributes left out take the standard's defaults.
    const ModelVariable& derivative = md.at("der(x)");
    EXPECT_EQ(derivative.causality, "local");
    EXPECT_EQ(derivative.variability, "continuous");
    EXPECT_EQ(derivative.initial, "calculated");
    EXPECT_EQ(derivative.derivativeOf, indexOf(md, "x"));
    EXPECT_EQ(md.at("u").initial, "");
    // Value reference 0 is both a Real and an Integer: unique per type only.
    EXPECT_EQ(md.at("time").valueReference, 0u);
    EXPECT_EQ(md.at("solver.substeps").valueReference, 0u);
    EXPECT_EQ(md.at("solver.substeps").type, VarType::Integer);
    // x is a state: no direct feedthrough from u.
    ASSERT_TRUE(md.at("x").dependencies.has_value());
    EXPECT_TRUE(md.at("x").dependencies->empty());
    EXPECT_FALSE(md.dependsDirectly(md.at("x"), indexOf(md, "u")));
}

TEST(ForeignImporter, ReadsEnumerationsAndFeedthrough) {
    const auto fmu = foreign("Stair");
    const ModelDescription& md = fmu->description();
    const ModelVariable& direction = md.at("direction");
    EXPECT_EQ(direction.type, VarType::Enumeration);
    const SimpleType* type = md.findType(direction.declaredType);
    ASSERT_NE(type, nullptr);
    ASSERT_EQ(type->items.size(), 2u);
    EXPECT_EQ(type->items[1].name, "down");
    EXPECT_EQ(type->items[1].value, 2);
    const ModelVariable& level = md.at("level[1]");
    ASSERT_TRUE(level.dependencies.has_value());
    ASSERT_EQ(level.dependencies->size(), 1u);
    EXPECT_EQ(level.dependencies->front(), indexOf(md, "offset.u"));
    EXPECT_EQ(level.dependenciesKind, std::vector<std::string>{"constant"});
    EXPECT_TRUE(md.dependsDirectly(level, indexOf(md, "offset.u")));
    EXPECT_EQ(md.at("nextTick").causality, "local");
}

TEST(ForeignImporter, RunsDahlquistAgainstTheClosedForm) {
    Instance instance(foreign("Dahlquist"), "dahlquist");  // fails unless the memory callbacks are given
    instance.setStart("k", "2");
    instance.setupExperiment(0.0, 1.0);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    const auto& md = instance.fmu()->description();
    const unsigned x[] = {md.at("x").valueReference, md.at("der(x)").valueReference};
    double value[2];
    for (int n = 0; n < 10; ++n) instance.doStep(0.1 * n, 0.1);
    instance.getReal(x, value);
    // Ten RK4 substeps of 0.01 s per step: local error (k dt)^5 / 120 ~ 3e-10 per substep.
    EXPECT_NEAR(value[0], std::exp(-2.0), 1e-9);
    EXPECT_DOUBLE_EQ(value[1], -2.0 * value[0]);
    instance.terminate();
}

TEST(ForeignImporter, SetsEnumerationsByItemNameOrNumber) {
    Instance instance(foreign("Stair"), "stair");
    instance.setStart("direction", "down");
    EXPECT_THROW(instance.setStart("direction", "sideways"), ImportError);
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    for (int n = 0; n < 5; ++n) instance.doStep(0.1 * n, 0.1);
    const unsigned counter[] = {instance.fmu()->description().at("counter").valueReference};
    int value[1];
    instance.getInteger(counter, value);
    EXPECT_EQ(value[0], -1);  // one tick (t = 0.5) downwards
}

TEST(ForeignImporter, ReportsAnOptionalFunctionTheFmuRefuses) {
    Instance instance(foreign("Stair"), "stair");
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    try {
        instance.getState();
        FAIL() << "fmi2GetFMUstate should have failed";
    } catch (const FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find("fmi2GetFMUstate: not supported by this FMU"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace avcosim::importer
