// The export layer in process, through its fmi2* functions, on ConformanceProbe (linked in):
// y = gain*u + x, x' = rate*u, greeting read from resources at initialization.
#include <gtest/gtest.h>

#include <cstdarg>
#include <string>
#include <vector>

#define AVCOSIM_FMI2_EXPORT  // declares the fmi2* prototypes
#include "fmi/fmi2_abi.h"

namespace {

enum Vr : fmi2ValueReference { u, y, x, averageInput, steps, greeting, gain, rate, stepOffset, enabled, discardSteps,
                               greetingFile, gainSquared };

struct Log {
    std::vector<std::pair<fmi2Status, std::string>> lines;
    bool has(const std::string& text) const {
        for (const auto& [status, line] : lines)
            if (line.find(text) != std::string::npos) return true;
        return false;
    }
};

void record(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    static_cast<Log*>(env)->lines.emplace_back(status, std::string(category) + ": " + text);
}

class Layer : public ::testing::Test {
protected:
    fmi2Component make(bool loggingOn = false) {
        callbacks_ = {record, nullptr, nullptr, nullptr, &log_};
        c_ = fmi2Instantiate("probe", fmi2CoSimulation, "{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}",
                             "file://" AVCOSIM_PROBE_RESOURCES "/", &callbacks_, fmi2False, loggingOn ? fmi2True : fmi2False);
        return c_;
    }
    void TearDown() override { fmi2FreeInstance(c_); }
    void start() {
        ASSERT_EQ(fmi2SetupExperiment(c_, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
        ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
        ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
    }
    double real(fmi2ValueReference vr) {
        double v = -1;
        EXPECT_EQ(fmi2GetReal(c_, &vr, 1, &v), fmi2OK);
        return v;
    }
    fmi2Status setReal(fmi2ValueReference vr, double v) { return fmi2SetReal(c_, &vr, 1, &v); }
    // Initialization reads this resource file; a missing one makes the unit throw UnitError.
    void initializeReading(fmi2String file) {
        const fmi2ValueReference vr = greetingFile;
        ASSERT_EQ(fmi2SetString(c_, &vr, 1, &file), fmi2OK);
        ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
        EXPECT_EQ(fmi2ExitInitializationMode(c_), fmi2Error);
    }

    Log log_;
    fmi2CallbackFunctions callbacks_{};
    fmi2Component c_ = nullptr;
};

TEST_F(Layer, FeedthroughIsComputedLazilyBeforeAGet) {
    ASSERT_NE(make(), nullptr);
    start();
    ASSERT_EQ(setReal(u, 1.5), fmi2OK);
    EXPECT_DOUBLE_EQ(real(y), 3.0);  // gain 2 * 1.5, no step taken
    ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.5, fmi2True), fmi2OK);
    EXPECT_DOUBLE_EQ(real(x), 0.75);
    EXPECT_DOUBLE_EQ(real(y), 3.75);
}

TEST_F(Layer, ParametersSetInInitializationModeAfterAGetAreApplied) {
    ASSERT_NE(make(), nullptr);
    ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
    EXPECT_DOUBLE_EQ(real(gainSquared), 4.0);  // initializes the unit with gain 2
    ASSERT_EQ(setReal(gain, 3.0), fmi2OK);
    EXPECT_DOUBLE_EQ(real(gainSquared), 9.0);
    ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
    EXPECT_EQ(setReal(gain, 4.0), fmi2Error);  // fixed after initialization
    EXPECT_TRUE(log_.has("'gain'"));
    EXPECT_EQ(setReal(rate, 2.0), fmi2OK);     // tunable
}

TEST_F(Layer, DiscardedStepLeavesTimeAndReportsStatus) {
    ASSERT_NE(make(), nullptr);
    start();
    ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
    const fmi2ValueReference discard = discardSteps;
    const fmi2Boolean on = fmi2True;
    ASSERT_EQ(fmi2SetBoolean(c_, &discard, 1, &on), fmi2OK);
    EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2Discard);
    double last = 0;
    fmi2Boolean terminated = fmi2True;
    EXPECT_EQ(fmi2GetRealStatus(c_, fmi2LastSuccessfulTime, &last), fmi2OK);
    EXPECT_DOUBLE_EQ(last, 0.1);
    EXPECT_EQ(fmi2GetBooleanStatus(c_, fmi2Terminated, &terminated), fmi2OK);
    EXPECT_EQ(terminated, fmi2False);
    fmi2Status status = fmi2OK;
    EXPECT_EQ(fmi2GetStatus(c_, fmi2DoStepStatus, &status), fmi2Discard);
    EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.05, fmi2True), fmi2Error);  // stepFailed: retry needs a state restore
    EXPECT_EQ(fmi2Terminate(c_), fmi2OK);
}

TEST_F(Layer, UnitFailurePutsTheInstanceInErrorUntilReset) {
    ASSERT_NE(make(), nullptr);
    initializeReading("missing.txt");
    EXPECT_TRUE(log_.has("missing.txt"));
    EXPECT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2Error);
    EXPECT_TRUE(log_.has("may not be called in state error"));
    ASSERT_EQ(fmi2Reset(c_), fmi2OK);
    start();  // reset restored greetingFile's start value
    fmi2String text = nullptr;
    const fmi2ValueReference g = greeting;
    ASSERT_EQ(fmi2GetString(c_, &g, 1, &text), fmi2OK);
    EXPECT_STREQ(text, "hello from the probe");
}

TEST_F(Layer, TerminateEndsTheUnitsRun) {
    ASSERT_NE(make(true), nullptr);
    start();
    ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
    ASSERT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2OK);
    EXPECT_FALSE(log_.has("finished after"));
    ASSERT_EQ(fmi2Terminate(c_), fmi2OK);
    EXPECT_TRUE(log_.has("logProbe: finished after 2 steps"));
    EXPECT_EQ(fmi2DoStep(c_, 0.2, 0.1, fmi2True), fmi2Error);
}

TEST_F(Layer, LogCategoriesFilterUnitMessagesButNeverErrors) {
    ASSERT_NE(make(false), nullptr);
    start();
    EXPECT_FALSE(log_.has("read greeting"));
    EXPECT_EQ(setReal(u, 1.0 / 0.0), fmi2Error);
    EXPECT_TRUE(log_.has("not finite"));  // errors are delivered with logging off
    EXPECT_DOUBLE_EQ(real(u), 0.0);

    ASSERT_EQ(fmi2Reset(c_), fmi2OK);
    const fmi2String probe = "logProbe";
    ASSERT_EQ(fmi2SetDebugLogging(c_, fmi2True, 1, &probe), fmi2OK);
    start();
    EXPECT_TRUE(log_.has("logProbe: read greeting"));
    const fmi2String unknown = "logNothing";
    EXPECT_EQ(fmi2SetDebugLogging(c_, fmi2True, 1, &unknown), fmi2Error);
}

TEST_F(Layer, PercentInMessagesReachesTheLoggerVerbatim) {
    ASSERT_NE(make(), nullptr);
    initializeReading("100%s.txt");
    EXPECT_TRUE(log_.has("100%s.txt"));
}

TEST_F(Layer, FmuStatePointersAreChecked) {
    ASSERT_NE(make(), nullptr);
    start();
    fmi2FMUstate state = nullptr;
    ASSERT_EQ(fmi2GetFMUstate(c_, &state), fmi2OK);
    fmi2FMUstate reused = state;
    ASSERT_EQ(fmi2GetFMUstate(c_, &reused), fmi2OK);
    EXPECT_EQ(reused, state);  // a given state is overwritten, not leaked
    int foreign = 0;
    fmi2FMUstate bogus = &foreign;
    EXPECT_EQ(fmi2SetFMUstate(c_, bogus), fmi2Error);
    EXPECT_EQ(fmi2FreeFMUstate(c_, &bogus), fmi2Error);
    std::size_t size = 0;
    ASSERT_EQ(fmi2SerializedFMUstateSize(c_, state, &size), fmi2OK);
    std::vector<char> small(size - 1);
    EXPECT_EQ(fmi2SerializeFMUstate(c_, state, small.data(), small.size()), fmi2Error);
    ASSERT_EQ(fmi2FreeFMUstate(c_, &state), fmi2OK);
    EXPECT_EQ(state, nullptr);
    EXPECT_EQ(fmi2SetFMUstate(c_, reused), fmi2Error);  // freed
}

TEST_F(Layer, TheSetupExperimentToleranceReachesTheUnitUntilReset) {
    ASSERT_NE(make(true), nullptr);
    ASSERT_EQ(fmi2SetupExperiment(c_, fmi2True, 1e-5, 0.0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
    ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
    EXPECT_TRUE(log_.has("logProbe: tolerance 1e-05"));
    EXPECT_FALSE(log_.has("no tolerance defined"));
    ASSERT_EQ(fmi2Reset(c_), fmi2OK);
    start();  // toleranceDefined = false
    EXPECT_TRUE(log_.has("logProbe: no tolerance defined"));
}

TEST_F(Layer, StepBeyondStopTimeIsRefused) {
    ASSERT_NE(make(), nullptr);
    ASSERT_EQ(fmi2SetupExperiment(c_, fmi2False, 0, 0.0, fmi2True, 0.15), fmi2OK);
    ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
    ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
    EXPECT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
    EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2Error);
    EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.05, fmi2True), fmi2OK);  // the shortened last step
}

}  // namespace
