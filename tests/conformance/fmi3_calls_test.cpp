// FMI 3.0 only: every fmi3* Co-Simulation call in every state the suite reaches, against the
// state machine (§2.3, §4.2.1) for an FMU without Event Mode, clocks or structural parameters,
// and what FMI 3.0 asks beyond FMI 2.0: the instantiation arguments, nValues, start values before
// initialization, fmi3DoStep's out-arguments, and refusals of what the description does not offer.
#include <cmath>
#include <cstring>

#include "tests/conformance/conformance_fixture.hpp"
#include "tests/conformance/fmi3_tested_fmu.hpp"

namespace avcosim::conformance {
namespace {

Status status(fmi3Status s) { return static_cast<Status>(s); }

class Fmi3Calls : public CallTable {
protected:
    const Fmi3TestedFmu& fmu() const { return static_cast<const Fmi3TestedFmu&>(*suiteOptions().fmu); }
    const Fmi3Functions& f() const { return fmu().functions(); }

    std::vector<Call> calls() const {
        using S = Reached;
        const std::set<S> getStates = {S::instantiated, S::initializationMode, S::stepMode, S::terminated};
        const std::set<S> setStates = {S::instantiated, S::initializationMode, S::stepMode};
        const std::set<S> all = getStates;
        const Probe real = settableProbe(md(), Kind::Float64), integer = settableProbe(md(), Kind::Int32);
        const Probe boolean = settableProbe(md(), Kind::Boolean), text = settableProbe(md(), Kind::String);
        const Probe readReal = readableProbe(md(), Kind::Float64), readInteger = readableProbe(md(), Kind::Int32);
        const Probe readBoolean = readableProbe(md(), Kind::Boolean), readText = readableProbe(md(), Kind::String);
        const auto* fn = &f();
        const double t0 = startTime(), h = stepSize();
        return {
            {"fmi3EnterInitializationMode", {S::instantiated},
             [=](void* c) { return status(fn->EnterInitializationMode(c, fmi3False, 0.0, t0, fmi3False, 0.0)); }},
            {"fmi3ExitInitializationMode", {S::initializationMode},
             [=](void* c) { return status(fn->ExitInitializationMode(c)); }},
            {"fmi3Terminate", {S::stepMode}, [=](void* c) { return status(fn->Terminate(c)); }},
            {"fmi3Reset", all, [=](void* c) { return status(fn->Reset(c)); }},
            {"fmi3SetDebugLogging", all, [=](void* c) { return status(fn->SetDebugLogging(c, fmi3False, 0, nullptr)); }},
            {"fmi3DoStep", {S::stepMode}, [=](void* c) {
                 bool event = false, terminate = false, early = false;
                 double last = 0;
                 return status(fn->DoStep(c, t0, h, fmi3True, &event, &terminate, &early, &last));
             }},
            {"fmi3GetFloat64", getStates,
             [=](void* c) { double x; return status(fn->GetFloat64(c, &readReal.vr, readReal.n, &x, readReal.n)); }},
            {"fmi3GetInt32", getStates, [=](void* c) {
                 fmi3Int32 x;
                 return status(fn->GetInt32(c, &readInteger.vr, readInteger.n, &x, readInteger.n));
             }},
            {"fmi3GetBoolean", getStates, [=](void* c) {
                 bool x;
                 return status(fn->GetBoolean(c, &readBoolean.vr, readBoolean.n, &x, readBoolean.n));
             }},
            {"fmi3GetString", getStates,
             [=](void* c) { fmi3String x; return status(fn->GetString(c, &readText.vr, readText.n, &x, readText.n)); }},
            {"fmi3SetFloat64", setStates,
             [=](void* c) { return status(fn->SetFloat64(c, &real.vr, real.n, &real.real, real.n)); }},
            {"fmi3SetInt32", setStates,
             [=](void* c) { return status(fn->SetInt32(c, &integer.vr, integer.n, &integer.integer, integer.n)); }},
            {"fmi3SetBoolean", setStates,
             [=](void* c) { return status(fn->SetBoolean(c, &boolean.vr, boolean.n, &boolean.boolean, boolean.n)); }},
            {"fmi3SetString", setStates, [=](void* c) {
                 const fmi3String x = text.text.c_str();
                 return status(fn->SetString(c, &text.vr, text.n, &x, text.n));
             }},
            // hasEventMode="false", no clocks, no structural parameters, maxOutputDerivativeOrder="0",
            // providesDirectionalDerivatives="false", Co-Simulation only: allowed in no state.
            {"fmi3EnterEventMode", {}, [=](void* c) { return status(fn->EnterEventMode(c)); }},
            {"fmi3EnterStepMode", {}, [=](void* c) { return status(fn->EnterStepMode(c)); }},
            {"fmi3UpdateDiscreteStates", {}, [=](void* c) {
                 bool a, b, d, e, g;
                 double next;
                 return status(fn->UpdateDiscreteStates(c, &a, &b, &d, &e, &g, &next));
             }},
            {"fmi3EnterConfigurationMode", {}, [=](void* c) { return status(fn->EnterConfigurationMode(c)); }},
            {"fmi3ExitConfigurationMode", {}, [=](void* c) { return status(fn->ExitConfigurationMode(c)); }},
            {"fmi3GetClock", {}, [=](void* c) {
                 bool x;
                 return status(fn->GetClock(c, &readReal.vr, 1, &x));
             }},
            {"fmi3GetOutputDerivatives", {}, [=](void* c) {
                 const fmi3Int32 order = 1;
                 double x;
                 return status(fn->GetOutputDerivatives(c, &readReal.vr, 1, &order, &x, 1));
             }},
            {"fmi3GetDirectionalDerivative", {}, [=](void* c) {
                 const double seed = 1;
                 double x;
                 return status(fn->GetDirectionalDerivative(c, &readReal.vr, 1, &readReal.vr, 1, &seed, 1, &x, 1));
             }},
            {"fmi3SetTime", {}, [=](void* c) { return status(fn->SetTime(c, t0)); }},
            {"fmi3EnterContinuousTimeMode", {}, [=](void* c) { return status(fn->EnterContinuousTimeMode(c)); }},
        };
    }

    fmi3Instance instantiate(const char* name, const char* token, const char* resources, bool eventModeUsed,
                             std::size_t nIntermediate, Fmi3Messages& messages) const {
        const fmi3ValueReference intermediate[] = {0};
        return f().InstantiateCoSimulation(name, token, resources, fmi3False, fmi3False, eventModeUsed, fmi3False,
                                           nIntermediate > 0 ? intermediate : nullptr, nIntermediate, &messages,
                                           collectFmi3Message, nullptr);
    }
};

TEST_F(Fmi3Calls, EachCallIsRefusedWhereForbiddenAndSucceedsWhereAllowed) { checkCalls(calls()); }

TEST_F(Fmi3Calls, InstantiateRejectsBadArguments) {
    Fmi3Messages messages;
    const std::string& resources = fmu().resourcePath();
    const char* token = md().instantiationToken.c_str();
    const auto refused = [&](const char* name, const char* tokenGiven, const char* path, bool eventModeUsed,
                             std::size_t nIntermediate) {
        const std::size_t before = messages.lines.size();
        fmi3Instance c = instantiate(name, tokenGiven, path, eventModeUsed, nIntermediate, messages);
        if (c != nullptr) f().FreeInstance(c);
        return c == nullptr && messages.lines.size() > before;  // refused, and said why
    };
    EXPECT_TRUE(refused("", token, resources.c_str(), false, 0));
    EXPECT_TRUE(refused(" \t", token, resources.c_str(), false, 0));
    EXPECT_TRUE(refused(nullptr, token, resources.c_str(), false, 0));
    EXPECT_TRUE(refused("x", "{not-the-token}", resources.c_str(), false, 0));
    EXPECT_TRUE(refused("x", nullptr, resources.c_str(), false, 0));
    EXPECT_TRUE(refused("x", token, resources.c_str(), true, 0));  // hasEventMode="false"
    EXPECT_TRUE(refused("x", token, resources.c_str(), false, 1));  // no intermediateUpdate variables
    EXPECT_TRUE(refused("x", token, "relative/resources/", false, 0));
    EXPECT_EQ(f().InstantiateModelExchange("x", token, resources.c_str(), fmi3False, fmi3False, &messages,
                                           collectFmi3Message),
              nullptr);
    EXPECT_EQ(f().InstantiateScheduledExecution("x", token, resources.c_str(), fmi3False, fmi3False, &messages,
                                                collectFmi3Message, nullptr, nullptr, nullptr),
              nullptr);
    EXPECT_FALSE(refused("x", token, resources.c_str(), false, 0));
    EXPECT_STREQ(f().GetVersion(), "3.0");
}

TEST_F(Fmi3Calls, NullInstanceIsAnError) {
    const fmi3ValueReference vr = 0;
    double value = 0;
    bool flag = false;
    double last = 0;
    EXPECT_EQ(f().DoStep(nullptr, startTime(), stepSize(), fmi3True, &flag, &flag, &flag, &last), fmi3Error);
    EXPECT_EQ(f().GetFloat64(nullptr, &vr, 1, &value, 1), fmi3Error);
    EXPECT_EQ(f().Terminate(nullptr), fmi3Error);
    f().FreeInstance(nullptr);  // ignored, as the standard says
}

TEST_F(Fmi3Calls, ValueCountsMustMatchTheScalarReferences) {
    auto instance = make("counts");
    initialize(*instance);
    const TestedVariable* real = anyFloat64(md());
    ASSERT_NE(real, nullptr);
    const fmi3ValueReference vrs[] = {real->valueReference, real->valueReference};
    double values[2] = {};
    EXPECT_EQ(f().GetFloat64(instance->handle(), vrs, 2, values, 1), fmi3Error);
    EXPECT_EQ(f().GetFloat64(instance->handle(), vrs, 1, values, 2), fmi3Error);
    EXPECT_EQ(f().GetFloat64(instance->handle(), vrs, 2, values, 2), fmi3OK);
    EXPECT_NO_THROW(run(*instance, 0, 1));
}

TEST_F(Fmi3Calls, StartValuesAreReadableBeforeInitialization) {
    auto instance = make("starts");
    int checked = 0;
    for (const TestedVariable& v : md().variables) {
        if (!v.start) continue;
        const unsigned vr[] = {v.valueReference};
        switch (v.kind) {
        case Kind::Float64: {
            double x[1];
            ASSERT_EQ(instance->getFloat64(vr, 1, x), Status::ok) << v.name;
            EXPECT_EQ(x[0], std::stod(*v.start)) << v.name;
            break;
        }
        case Kind::Int32: {
            int x[1];
            ASSERT_EQ(instance->getInt32(vr, 1, x), Status::ok) << v.name;
            EXPECT_EQ(x[0], std::stoi(*v.start)) << v.name;
            break;
        }
        case Kind::Boolean: {
            bool x[1];
            ASSERT_EQ(instance->getBoolean(vr, 1, x), Status::ok) << v.name;
            EXPECT_EQ(x[0], *v.start == "true" || *v.start == "1") << v.name;
            break;
        }
        case Kind::String: {
            const char* x[1] = {nullptr};
            ASSERT_EQ(instance->getString(vr, 1, x), Status::ok) << v.name;
            EXPECT_STREQ(x[0], v.start->c_str()) << v.name;
            break;
        }
        }
        ++checked;
    }
    RecordProperty("startValuesChecked", checked);
    for (const TestedVariable& v : md().variables) {
        if (v.start || v.causality == "independent" || v.kind != Kind::Float64) continue;
        const unsigned vr[] = {v.valueReference};
        double x[1];
        EXPECT_EQ(instance->getFloat64(vr, 1, x), Status::error) << v.name << " has no start value to read";
    }
}

TEST_F(Fmi3Calls, DoStepWritesItsOutArguments) {
    auto instance = make("out-arguments");
    initialize(*instance);
    bool event = true, terminate = true, early = true;
    double last = -1;
    ASSERT_EQ(f().DoStep(instance->handle(), startTime(), stepSize(), fmi3True, &event, &terminate, &early, &last),
              fmi3OK);
    EXPECT_FALSE(event);
    EXPECT_FALSE(terminate);
    EXPECT_FALSE(early);
    EXPECT_NEAR(last, startTime() + stepSize(), 1e-12 * (1 + std::abs(startTime())));
    const double t = startTime() + stepSize();
    EXPECT_EQ(f().DoStep(instance->handle(), t, stepSize(), fmi3True, &event, &terminate, &early, nullptr), fmi3Error);
    // The independent variable follows the steps.
    const TestedVariable* time = nullptr;
    for (const TestedVariable& v : md().variables)
        if (v.causality == "independent") time = &v;
    ASSERT_NE(time, nullptr) << "no independent variable (FMI 3.0 §2.4.7.4 requires exactly one)";
    double now = 0;
    ASSERT_EQ(instance->getFloat64(&time->valueReference, 1, &now), Status::ok);
    EXPECT_EQ(now, last);
}

}  // namespace
}  // namespace avcosim::conformance
