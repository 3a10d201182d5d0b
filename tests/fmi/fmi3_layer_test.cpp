// The export layer in process, through its fmi3* functions, on ConformanceProbe (linked in):
// y = gain*u + x, x' = rate*u, greeting read from resources at initialization. What FMI 3.0 asks
// beyond FMI 2.0: the instantiation arguments, start values before initialization, nValues,
// fmi3DoStep's out-arguments, a discarded step that stays in Step Mode, '#' in messages, the
// independent variable, and the functions of capabilities this FMU does not offer.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#define AVCOSIM_FMI3_EXPORT  // declares the fmi3* prototypes
#include "fmi/fmi3_abi.h"

namespace {

enum Vr : fmi3ValueReference { u, y, x, averageInput, steps, greeting, gain, rate, stepOffset, enabled, discardSteps,
                               greetingFile, gainSquared, time };

constexpr const char* kToken = "{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}";
constexpr const char* kResources = AVCOSIM_PROBE_RESOURCES "/";

struct Messages {
    std::vector<std::pair<fmi3Status, std::string>> lines;
    bool has(const std::string& text) const {
        for (const auto& [status, line] : lines)
            if (line.find(text) != std::string::npos) return true;
        return false;
    }
};

void collect(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    static_cast<Messages*>(env)->lines.emplace_back(status, std::string(category) + ": " + message);
}

class Fmi3Layer : public ::testing::Test {
protected:
    fmi3Instance instantiate(const char* name, const char* token, const char* resources, bool eventModeUsed = false,
                             std::size_t nIntermediate = 0) {
        const fmi3ValueReference intermediate[] = {u};
        return fmi3InstantiateCoSimulation(name, token, resources, fmi3False, fmi3False, eventModeUsed, fmi3False,
                                           nIntermediate > 0 ? intermediate : nullptr, nIntermediate, &messages_,
                                           collect, nullptr);
    }
    void SetUp() override { instance_ = instantiate("probe", kToken, kResources); }
    void TearDown() override { fmi3FreeInstance(instance_); }
    void initialize(double stopTime = 0.0) {
        ASSERT_EQ(fmi3EnterInitializationMode(instance_, fmi3False, 0.0, 0.0, stopTime > 0.0, stopTime), fmi3OK);
        ASSERT_EQ(fmi3ExitInitializationMode(instance_), fmi3OK);
    }
    double float64(fmi3ValueReference vr) {
        double v = -1;
        EXPECT_EQ(fmi3GetFloat64(instance_, &vr, 1, &v, 1), fmi3OK);
        return v;
    }
    struct StepResult {
        fmi3Status status;
        bool eventHandlingNeeded, terminateSimulation, earlyReturn;
        double lastSuccessfulTime;
    };
    StepResult step(double t, double h) {
        StepResult r{fmi3OK, true, true, true, -1.0};
        r.status = fmi3DoStep(instance_, t, h, fmi3True, &r.eventHandlingNeeded, &r.terminateSimulation,
                              &r.earlyReturn, &r.lastSuccessfulTime);
        return r;
    }

    Messages messages_;
    fmi3Instance instance_ = nullptr;
};

TEST_F(Fmi3Layer, InstantiationChecksItsArguments) {
    ASSERT_NE(instance_, nullptr);
    EXPECT_STREQ(fmi3GetVersion(), "3.0");
    EXPECT_EQ(instantiate("  ", kToken, kResources), nullptr);
    EXPECT_TRUE(messages_.has("instanceName is empty"));
    EXPECT_EQ(instantiate("p", "{wrong}", kResources), nullptr);
    EXPECT_TRUE(messages_.has("'{wrong}' does not match"));
    EXPECT_EQ(instantiate("p", kToken, kResources, true), nullptr);
    EXPECT_TRUE(messages_.has("hasEventMode"));
    EXPECT_EQ(instantiate("p", kToken, kResources, false, 1), nullptr);
    EXPECT_TRUE(messages_.has("intermediateUpdate"));
    EXPECT_EQ(instantiate("p", kToken, nullptr), nullptr);  // the probe reads its greeting from resources/
    EXPECT_TRUE(messages_.has("resourcePath is NULL"));
    EXPECT_EQ(instantiate("p", kToken, "relative/resources/"), nullptr);
    EXPECT_TRUE(messages_.has("not an absolute path"));
    EXPECT_EQ(fmi3InstantiateModelExchange("p", kToken, kResources, fmi3False, fmi3False, &messages_, collect), nullptr);
    EXPECT_TRUE(messages_.has("Co-Simulation only"));
    for (const auto& [status, line] : messages_.lines) EXPECT_EQ(status, fmi3Error) << line;
}

TEST_F(Fmi3Layer, ResourcePathWithoutSeparatorOrAsFileUriReachesTheUnit) {
    for (const std::string& resources : {std::string(AVCOSIM_PROBE_RESOURCES), "file://" + std::string(kResources)}) {
        fmi3Instance other = instantiate("other", kToken, resources.c_str());
        ASSERT_NE(other, nullptr) << resources;
        ASSERT_EQ(fmi3EnterInitializationMode(other, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
        EXPECT_EQ(fmi3ExitInitializationMode(other), fmi3OK) << resources;  // reads greeting.txt
        fmi3FreeInstance(other);
    }
}

TEST_F(Fmi3Layer, StartValuesCanBeReadBeforeInitialization) {
    EXPECT_DOUBLE_EQ(float64(gain), 2.0);
    EXPECT_DOUBLE_EQ(float64(time), 0.0);
    const fmi3ValueReference vr = y;  // calculated: no start value
    double value = 0;
    EXPECT_EQ(fmi3GetFloat64(instance_, &vr, 1, &value, 1), fmi3Error);
    EXPECT_TRUE(messages_.has("has no start value"));
    fmi3String text = nullptr;
    const fmi3ValueReference file = greetingFile;
    ASSERT_EQ(fmi3GetString(instance_, &file, 1, &text, 1), fmi3OK);
    EXPECT_STREQ(text, "greeting.txt");
}

TEST_F(Fmi3Layer, ValueCountsMustMatchTheScalarReferences) {
    initialize();
    const fmi3ValueReference vrs[] = {y, x};
    double values[2] = {};
    EXPECT_EQ(fmi3GetFloat64(instance_, vrs, 2, values, 1), fmi3Error);
    EXPECT_TRUE(messages_.has("nValues = 1"));
    EXPECT_EQ(fmi3SetFloat64(instance_, vrs, 1, values, 2), fmi3Error);
    EXPECT_EQ(fmi3GetFloat64(instance_, vrs, 2, values, 2), fmi3OK);
}

TEST_F(Fmi3Layer, TypesNoVariableHasAreRefusedByReference) {
    initialize();
    EXPECT_EQ(fmi3GetFloat32(instance_, nullptr, 0, nullptr, 0), fmi3OK);
    const fmi3ValueReference vr = gain;
    float f = 0;
    EXPECT_EQ(fmi3GetFloat32(instance_, &vr, 1, &f, 1), fmi3Error);
    EXPECT_TRUE(messages_.has("'gain' of type Float64, not Float32"));
    std::int64_t i = 0;
    const fmi3ValueReference unknown = 999;
    EXPECT_EQ(fmi3SetInt64(instance_, &unknown, 1, &i, 1), fmi3Error);
    EXPECT_TRUE(messages_.has("value reference 999 is unknown"));
    std::int32_t i32 = 0;
    EXPECT_EQ(fmi3GetInt32(instance_, &vr, 1, &i32, 1), fmi3Error);  // gain is a Float64
}

TEST_F(Fmi3Layer, DoStepWritesItsOutArgumentsAndAdvancesTime) {
    initialize();
    const fmi3ValueReference in = u;
    const double one = 1.0;
    ASSERT_EQ(fmi3SetFloat64(instance_, &in, 1, &one, 1), fmi3OK);
    const StepResult r = step(0.0, 0.5);
    EXPECT_EQ(r.status, fmi3OK);
    EXPECT_FALSE(r.eventHandlingNeeded);
    EXPECT_FALSE(r.terminateSimulation);
    EXPECT_FALSE(r.earlyReturn);
    EXPECT_DOUBLE_EQ(r.lastSuccessfulTime, 0.5);
    EXPECT_DOUBLE_EQ(float64(time), 0.5);
    EXPECT_DOUBLE_EQ(float64(x), 0.5);
    bool flag = false;
    EXPECT_EQ(fmi3DoStep(instance_, 0.5, 0.5, fmi3True, &flag, &flag, &flag, nullptr), fmi3Error);
    EXPECT_TRUE(messages_.has("lastSuccessfulTime is a null pointer"));
    const StepResult refused = step(0.5, std::nan(""));
    EXPECT_EQ(refused.status, fmi3Error);
    EXPECT_DOUBLE_EQ(refused.lastSuccessfulTime, 0.5);  // written even for a refused step
}

TEST_F(Fmi3Layer, DiscardedStepStaysInStepModeAtItsStart) {
    ASSERT_EQ(fmi3SetDebugLogging(instance_, fmi3True, 0, nullptr), fmi3OK);
    initialize();
    ASSERT_EQ(step(0.0, 0.1).status, fmi3OK);
    const fmi3ValueReference discard = discardSteps;
    const bool on = true, off = false;
    ASSERT_EQ(fmi3SetBoolean(instance_, &discard, 1, &on, 1), fmi3OK);
    const StepResult r = step(0.1, 0.1);
    EXPECT_EQ(r.status, fmi3Discard);
    EXPECT_DOUBLE_EQ(r.lastSuccessfulTime, 0.1);
    EXPECT_TRUE(messages_.has("logStatusDiscard: the step from 0.100000 by 0.100000 was discarded"));
    // Unlike FMI 2.0's stepFailed, the importer may go on from the same point at once.
    ASSERT_EQ(fmi3SetBoolean(instance_, &discard, 1, &off, 1), fmi3OK);
    EXPECT_EQ(step(0.1, 0.05).status, fmi3OK);
}

TEST_F(Fmi3Layer, TerminatedInstanceOnlyAnswersGetsAndReset) {
    initialize();
    ASSERT_EQ(step(0.0, 0.1).status, fmi3OK);
    ASSERT_EQ(fmi3Terminate(instance_), fmi3OK);
    EXPECT_EQ(fmi3Terminate(instance_), fmi3Error);
    EXPECT_EQ(step(0.1, 0.1).status, fmi3Error);
    EXPECT_TRUE(messages_.has("fmi3DoStep may not be called in state Terminated"));
    EXPECT_DOUBLE_EQ(float64(time), 0.1);
    ASSERT_EQ(fmi3Reset(instance_), fmi3OK);
    EXPECT_DOUBLE_EQ(float64(time), 0.0);
    initialize();
}

TEST_F(Fmi3Layer, UnitFailureLeavesValuesReadableUntilReset) {
    const fmi3ValueReference file = greetingFile;
    const fmi3String missing = "missing#1.txt";
    ASSERT_EQ(fmi3SetString(instance_, &file, 1, &missing, 1), fmi3OK);
    ASSERT_EQ(fmi3EnterInitializationMode(instance_, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    EXPECT_EQ(fmi3ExitInitializationMode(instance_), fmi3Error);
    EXPECT_TRUE(messages_.has("missing##1.txt"));  // '#' is doubled: it would otherwise name a variable
    EXPECT_EQ(step(0.0, 0.1).status, fmi3Error);
    EXPECT_DOUBLE_EQ(float64(gain), 2.0);
    ASSERT_EQ(fmi3Reset(instance_), fmi3OK);
    initialize();
}

TEST_F(Fmi3Layer, CapabilitiesNotOfferedAreRefusedWithTheReason) {
    initialize();
    EXPECT_EQ(fmi3EnterEventMode(instance_), fmi3Error);
    EXPECT_TRUE(messages_.has("hasEventMode=\"false\""));
    EXPECT_EQ(fmi3EnterConfigurationMode(instance_), fmi3Error);
    EXPECT_TRUE(messages_.has("no structural parameters"));
    EXPECT_EQ(fmi3SetTime(instance_, 1.0), fmi3Error);
    const fmi3ValueReference vr = y;
    const fmi3Int32 order = 1;
    double derivative = 0;
    EXPECT_EQ(fmi3GetOutputDerivatives(instance_, &vr, 1, &order, &derivative, 1), fmi3Error);
    EXPECT_TRUE(messages_.has("maxOutputDerivativeOrder"));
    EXPECT_EQ(step(0.0, 0.1).status, fmi3OK);  // none of it changed the state
}

TEST_F(Fmi3Layer, FmuStateRoundTripThroughSerialization) {
    initialize();
    const fmi3ValueReference in = u;
    const double one = 1.0;
    ASSERT_EQ(fmi3SetFloat64(instance_, &in, 1, &one, 1), fmi3OK);
    ASSERT_EQ(step(0.0, 0.1).status, fmi3OK);
    fmi3FMUState state = nullptr;
    ASSERT_EQ(fmi3GetFMUState(instance_, &state), fmi3OK);
    std::size_t size = 0;
    ASSERT_EQ(fmi3SerializedFMUStateSize(instance_, state, &size), fmi3OK);
    std::vector<fmi3Byte> bytes(size);
    ASSERT_EQ(fmi3SerializeFMUState(instance_, state, bytes.data(), bytes.size()), fmi3OK);
    ASSERT_EQ(fmi3FreeFMUState(instance_, &state), fmi3OK);
    ASSERT_EQ(step(0.1, 0.1).status, fmi3OK);
    const double later = float64(x);
    fmi3FMUState restored = nullptr;
    ASSERT_EQ(fmi3DeserializeFMUState(instance_, bytes.data(), bytes.size(), &restored), fmi3OK);
    ASSERT_EQ(fmi3SetFMUState(instance_, restored), fmi3OK);
    EXPECT_DOUBLE_EQ(float64(time), 0.1);
    ASSERT_EQ(step(0.1, 0.1).status, fmi3OK);
    EXPECT_EQ(float64(x), later);
    EXPECT_EQ(fmi3FreeFMUState(instance_, &restored), fmi3OK);
}

}  // namespace
