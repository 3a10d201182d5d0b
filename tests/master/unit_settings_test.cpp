// The master's unit settings against the units themselves: every parameter name they bind is a
// parameter of that unit's model description (the file the FMU packs) with the type bound, and
// every number crosses as text that reads back to the same double, both as the importer and the
// units parse it and through the packed plant unit itself.
#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"
#include "master/importer/model_description.hpp"
#include "core/signal/number_list.hpp"
#include "master/stepping/loaded_component.hpp"
#include "master/studies/common/unit_settings.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>

namespace avcosim::master {
namespace {

// Values whose shortest decimal form is far from 17 digits, tiny, huge or one ulp off a round number.
const std::vector<double> kAwkward{0.1,
                                   1.0 / 3.0,
                                   2.0 / 3.0 * 1e-6,
                                   std::nextafter(2.0, 3.0),
                                   std::nextafter(1e-6, 0.0),
                                   5e-324,
                                   std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::min(),
                                   123456789.12345679};

double awkward(std::size_t i) { return kAwkward[i % kAwkward.size()]; }

ThreeCartPlantSettings everyPlantSetting() {
    return {.structure = "robust_study",
            .actuatorGain = awkward(0),
            .actuatorPole = awkward(1),
            .inputDelay = awkward(2),
            .delayBufferLength = 16,
            .cartMass = {awkward(5), awkward(6), awkward(7)},
            .springStiffness = {awkward(3), awkward(4), awkward(5), awkward(6)},
            .springDamping = {awkward(7), awkward(8), awkward(0), awkward(1)},
            .sensorNoiseStd = awkward(2),
            .noiseSeed = 7};
}

adaptive::FxLmsOptions plainFxlms() {
    return {.length = 500, .stepSize = awkward(1), .leakage = awkward(4), .normalised = true, .regularisation = awkward(2)};
}

adaptive::TransformDomainFxLmsOptions transformDomainFxlms() {
    return {.length = 640, .stepSize = awkward(0), .leakage = awkward(3), .powerWindow = awkward(8),
            .regularisation = awkward(1)};
}

struct UnitBindings {
    std::string unit;  // model identifier: modelDescription/<unit>.xml
    std::vector<SsdParameter> bindings;
};

// Every settings struct with every field set, for each unit that takes it.
std::vector<UnitBindings> everyUnitsBindings() {
    std::vector<UnitBindings> all{
        {"ThreeCartPlant", parameterBindings(everyPlantSetting())},
        {"DisturbanceSource", parameterBindings(DisturbanceSourceSettings{ColouredNoiseDisturbance{
                                  .noiseStd = awkward(0), .seed = 3, .filterGain = awkward(1), .filterPole = awkward(2)}})},
        {"DisturbanceSource",
         parameterBindings(DisturbanceSourceSettings{MultisineDisturbance{{kAwkward, kAwkward, kAwkward}}})},
        {"FxlmsController", parameterBindings(FxlmsControllerSettings{plainFxlms(), "s.json", "", awkward(3)})},
        {"FxlmsController",
         parameterBindings(FxlmsControllerSettings{transformDomainFxlms(), "s.json", "c.json", awkward(4)})},
        {"FeedbackFxlmsController", parameterBindings(FeedbackFxlmsControllerSettings{plainFxlms(), "s.json", 0.5})},
        {"FeedbackFxlmsController",
         parameterBindings(FeedbackFxlmsControllerSettings{transformDomainFxlms(), "s.json", 0.5})},
        {"RlsFeedforwardController",
         parameterBindings(RlsFeedforwardControllerSettings{
             {.order = 70, .forgettingFactor = awkward(0), .initialInverseCovariance = awkward(1)}, "s.json", "c.json",
             awkward(2)})},
        {"NlmsIdentifier", parameterBindings(NlmsIdentifierSettings{{.length = 800, .stepSize = awkward(3),
                                                                     .regularisation = awkward(4)},
                                                                    awkward(5), 9, "e.json", "t.json"})},
    };
    for (const char* unit : {"LtiController", "HinfController", "MuController", "MixedMuController",
                             "MixedMuReducedController", "MuForceTermsController", "MixedMuForceTermsController",
                             "MixedMuForceTermsReducedController"})
        all.push_back({unit, parameterBindings(LtiControllerSettings{"k.json", awkward(6)})});
    return all;
}

TEST(UnitSettings, EveryBoundNameIsAParameterOfTheUnitWithTheBoundType) {
    for (const auto& [unit, bindings] : everyUnitsBindings()) {
        const auto description =
            importer::parseModelDescription(std::filesystem::path(AVCOSIM_MODEL_DESCRIPTIONS) / (unit + ".xml"));
        ASSERT_FALSE(bindings.empty()) << unit;
        for (const SsdParameter& p : bindings) {
            const importer::ModelVariable* v = description.find(p.name);
            ASSERT_NE(v, nullptr) << unit << " has no variable '" << p.name << "'";
            EXPECT_EQ(v->causality, "parameter") << unit << "." << p.name;
            ASSERT_TRUE(p.type.has_value()) << unit << "." << p.name;
            EXPECT_EQ(*p.type, ssdTypeOf(v->type)) << unit << "." << p.name;
        }
    }
}

// The bits of the double the text stands for, parsed as the importer parses a Real start value.
std::uint64_t bitsOf(const std::string& text) {
    double value = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    EXPECT_TRUE(r.ec == std::errc{} && r.ptr == text.data() + text.size()) << text;
    return std::bit_cast<std::uint64_t>(value);
}

const SsdParameter& binding(const std::vector<SsdParameter>& bindings, const std::string& name) {
    for (const auto& p : bindings)
        if (p.name == name) return p;
    throw std::runtime_error("no binding " + name);
}

TEST(UnitSettings, RealsAndListsOfRealsReadBackBitForBit) {
    const ThreeCartPlantSettings plant = everyPlantSetting();
    const auto bindings = parameterBindings(plant);
    EXPECT_EQ(bitsOf(binding(bindings, "actuatorGain").value), std::bit_cast<std::uint64_t>(*plant.actuatorGain));
    EXPECT_EQ(bitsOf(binding(bindings, "inputDelay").value), std::bit_cast<std::uint64_t>(*plant.inputDelay));
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(bitsOf(binding(bindings, "k" + std::to_string(i + 1)).value),
                  std::bit_cast<std::uint64_t>(plant.springStiffness[i]));
        EXPECT_EQ(bitsOf(binding(bindings, "b" + std::to_string(i + 1)).value),
                  std::bit_cast<std::uint64_t>(plant.springDamping[i]));
    }
    const signal::Multisine tones{kAwkward, kAwkward, kAwkward};
    const auto multisine = parameterBindings(DisturbanceSourceSettings{MultisineDisturbance{tones}});
    // As the DisturbanceSource unit reads its lists.
    const std::vector<double> amplitudes = signal::parseNumberList(binding(multisine, "amplitudes").value, "amplitudes");
    ASSERT_EQ(amplitudes.size(), kAwkward.size());
    for (std::size_t i = 0; i < kAwkward.size(); ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(amplitudes[i]), std::bit_cast<std::uint64_t>(kAwkward[i])) << i;
}

TEST(UnitSettings, AFilterOptionTheUnitCannotTakeIsRefused) {
    adaptive::TransformDomainFxLmsOptions damped = transformDomainFxlms();
    damped.damping = 0.99;
    EXPECT_THROW(parameterBindings(FxlmsControllerSettings{damped, "s.json", "", 0.0}), std::invalid_argument);
    adaptive::RlsOptions bounded{.order = 70};
    bounded.divergenceBound = 1e6;
    EXPECT_THROW(parameterBindings(RlsFeedforwardControllerSettings{bounded, "s.json", "", 0.0}), std::invalid_argument);
}

// Through the packed plant unit: the start values set from the bindings are the values the unit
// holds once initialised.
TEST(UnitSettings, ThePlantUnitHoldsExactlyTheSettingsValues) {
    ThreeCartPlantSettings plant{.structure = "robust_study",
                                 .actuatorGain = 50.000000000000007,
                                 .actuatorPole = 1.0 / 3.0 * 150.0,
                                 .inputDelay = 0.0,
                                 .cartMass = {1.0 / 3.0, std::nextafter(1.0, 2.0), 0.9},
                                 .springStiffness = {0.1, 2.0 / 3.0, std::nextafter(2.0, 3.0), 1.7},
                                 .springDamping = {1e-2 / 3.0, std::nextafter(0.01, 0.0), 0.012, 0.008},
                                 .sensorNoiseStd = 1e-3 / 7.0};
    const auto fmu = importer::Fmu::load(std::filesystem::path(AVCOSIM_TEST_FMU_DIR) / "ThreeCartPlant.fmu");
    importer::Instance instance(fmu, "plant");
    const auto bindings = parameterBindings(plant);
    for (const auto& p : bindings) instance.setStart(p.name, p.value);
    instance.setupExperiment(0.0, 1.0);
    instance.enterInitializationMode();
    for (const auto& p : bindings) {
        if (p.type != SsdType::Real) continue;
        const std::array<unsigned, 1> vr{fmu->description().at(p.name).valueReference};
        std::array<double, 1> held{};
        instance.getReal(vr, held);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(held[0]), bitsOf(p.value)) << p.name << " = " << p.value;
    }
    EXPECT_EQ(bitsOf(binding(bindings, "k3").value), std::bit_cast<std::uint64_t>(plant.springStiffness[2]));
    instance.exitInitializationMode();
    instance.terminate();
}

}  // namespace
}  // namespace avcosim::master
