// The packed ThreeCartPlant and DisturbanceSource FMUs through their C ABI.
#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"
#include "core/lti/state_space.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"
#include "tests/plant/urdf_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace avcosim::plant {
namespace {

using importer::FmiCallError;
using importer::Fmu;
using importer::Instance;

std::shared_ptr<Fmu> plantFmu() {
    static const auto fmu = Fmu::load(AVCOSIM_PLANT_FMU);
    return fmu;
}
std::shared_ptr<Fmu> sourceFmu() {
    static const auto fmu = Fmu::load(AVCOSIM_SOURCE_FMU);
    return fmu;
}

unsigned vr(const Instance& i, const char* name) { return i.fmu()->description().at(name).valueReference; }

void setString(Instance& i, const char* name, const std::string& value) {
    const unsigned r[] = {vr(i, name)};
    const std::string v[] = {value};
    i.setString(r, v);
}

void setReal(Instance& i, const char* name, double value) {
    const unsigned r[] = {vr(i, name)};
    const double v[] = {value};
    i.setReal(r, v);
}

double getReal(Instance& i, const char* name) {
    const unsigned r[] = {vr(i, name)};
    double v[1];
    i.getReal(r, v);
    return v[0];
}

void initialize(Instance& i) {
    i.setupExperiment(0.0);
    i.enterInitializationMode();
    i.exitInitializationMode();
}

TEST(PackedPlant, StepResponseEqualsTheExactSolution) {
    Instance plant(plantFmu(), "plant");
    setString(plant, "structure", "adaptive_study");
    initialize(plant);
    const double h = 1.0 / 1600;
    const int steps = 800;
    setReal(plant, "u", 1.0);
    for (int k = 0; k < steps; ++k) plant.doStep(k * h, h);
    // From rest under a unit command: [exp([A B; 0 0] t)]_12 [1; 0] at t = 0.5 s.
    const auto exact = lti::discretizeZoh(plantModel(loadStructure(test::shippedStructure("adaptive_study"))), steps * h);
    const char* states[] = {"x1", "x2", "x3", "v1", "v2", "v3", "fs"};
    for (int i = 0; i < 7; ++i)
        EXPECT_NEAR(getReal(plant, states[i]), exact.B(i, 0), 1e-9 * std::abs(exact.B(i, 0))) << states[i];
    plant.terminate();
}

void expectInitializationError(const std::string& structure, const std::string& words) {
    Instance plant(plantFmu(), "plant");
    setString(plant, "structure", structure);
    try {
        initialize(plant);
        ADD_FAILURE() << "no error for " << structure;
    } catch (const FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

using PackedPlantErrors = test::UrdfVariants;

TEST_F(PackedPlantErrors, MissingOrMalformedStructureIsAnErrorWithItsReason) {
    expectInitializationError("/nonexistent/structure.urdf", "no such URDF file");
    expectInitializationError(variant("</robot>", "").string(), "malformed XML");
    expectInitializationError(variant(R"(<mass value="1"/>)", R"(<mass value="-1"/>)").string(), "mass of cart1");
}

TEST(PackedPlant, NanInputIsRefusedAndTheInputKeepsItsValue) {
    Instance plant(plantFmu(), "plant");
    initialize(plant);
    setReal(plant, "d", 1.0);
    try {
        setReal(plant, "d", std::nan(""));
        ADD_FAILURE() << "NaN accepted";
    } catch (const FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    }
    EXPECT_EQ(getReal(plant, "d"), 1.0);
    EXPECT_EQ(getReal(plant, "a1"), 1.0);  // robust study: m1 = 1
}

TEST(PackedSource, MultisineThroughTheFmu) {
    Instance source(sourceFmu(), "source");
    setString(source, "kind", "multisine");
    setString(source, "amplitudes", "1,0.25");
    setString(source, "frequencies", "10,40");
    initialize(source);
    const double h = 1.0 / 1600;
    for (int k = 1; k <= 100; ++k) {
        source.doStep((k - 1) * h, h);
        const double t = k * h;
        EXPECT_NEAR(getReal(source, "d"), std::sin(2 * std::numbers::pi * 10 * t) + 0.25 * std::sin(2 * std::numbers::pi * 40 * t), 1e-12);
    }
}

TEST(PackedSource, MismatchedListsAreAnError) {
    Instance source(sourceFmu(), "source");
    setString(source, "kind", "multisine");
    setString(source, "amplitudes", "1,2,3");
    setString(source, "frequencies", "10,40");
    try {
        initialize(source);
        ADD_FAILURE() << "no error";
    } catch (const FmiCallError& e) {
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(std::string(e.what()).find("3 amplitudes, 2 frequencies"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace avcosim::plant
