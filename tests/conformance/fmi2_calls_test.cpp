// FMI 2.0 only: every fmi2* Co-Simulation call in every state the suite reaches, against the
// standard's table (§4.2.4), and the arguments of fmi2Instantiate.
#include "tests/conformance/conformance_fixture.hpp"
#include "tests/conformance/fmi2_tested_fmu.hpp"

namespace avcosim::conformance {
namespace {

class Fmi2Calls : public CallTable {
protected:
    const Fmi2TestedFmu& fmu() const { return static_cast<const Fmi2TestedFmu&>(*suiteOptions().fmu); }
    const importer::Fmi2Functions& f() const { return fmu().functions(); }

    std::vector<Call> calls() const {
        using S = Reached;
        const std::set<S> getStates = {S::initializationMode, S::stepMode, S::terminated};
        const std::set<S> setStates = {S::instantiated, S::initializationMode, S::stepMode};
        const std::set<S> all = {S::instantiated, S::initializationMode, S::stepMode, S::terminated};
        const Probe real = settableProbe(md(), Kind::Float64), integer = settableProbe(md(), Kind::Int32);
        const Probe boolean = settableProbe(md(), Kind::Boolean), text = settableProbe(md(), Kind::String);
        const Probe anyReal = readableProbe(md(), Kind::Float64);
        const auto* fn = &f();
        const double t0 = startTime(), h = stepSize();
        const auto status = [](fmi2Status s) { return static_cast<Status>(s); };
        return {
            {"fmi2SetupExperiment", {S::instantiated},
             [=](void* c) { return status(fn->setupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0)); }},
            {"fmi2EnterInitializationMode", {S::instantiated}, [=](void* c) { return status(fn->enterInitializationMode(c)); }},
            {"fmi2ExitInitializationMode", {S::initializationMode},
             [=](void* c) { return status(fn->exitInitializationMode(c)); }},
            {"fmi2Terminate", {S::stepMode}, [=](void* c) { return status(fn->terminate(c)); }},
            {"fmi2Reset", all, [=](void* c) { return status(fn->reset(c)); }},
            {"fmi2SetDebugLogging", all, [=](void* c) { return status(fn->setDebugLogging(c, fmi2False, 0, nullptr)); }},
            {"fmi2DoStep", {S::stepMode}, [=](void* c) { return status(fn->doStep(c, t0, h, fmi2True)); }},
            {"fmi2GetReal", getStates, [=](void* c) { double x; return status(fn->getReal(c, &anyReal.vr, anyReal.n, &x)); }},
            {"fmi2GetInteger", getStates, [=](void* c) { int x; return status(fn->getInteger(c, &integer.vr, integer.n, &x)); }},
            {"fmi2GetBoolean", getStates, [=](void* c) { int x; return status(fn->getBoolean(c, &boolean.vr, boolean.n, &x)); }},
            {"fmi2GetString", getStates,
             [=](void* c) { fmi2String x; return status(fn->getString(c, &text.vr, text.n, &x)); }},
            {"fmi2SetReal", setStates, [=](void* c) { return status(fn->setReal(c, &real.vr, real.n, &real.real)); }},
            {"fmi2SetInteger", setStates,
             [=](void* c) { return status(fn->setInteger(c, &integer.vr, integer.n, &integer.integer)); }},
            {"fmi2SetBoolean", setStates, [=](void* c) {
                 const fmi2Boolean x = boolean.boolean ? fmi2True : fmi2False;
                 return status(fn->setBoolean(c, &boolean.vr, boolean.n, &x));
             }},
            {"fmi2SetString", setStates, [=](void* c) {
                 const fmi2String x = text.text.c_str();
                 return status(fn->setString(c, &text.vr, text.n, &x));
             }},
            {"fmi2CancelStep", {}, [=](void* c) { return status(fn->cancelStep(c)); }},
            {"fmi2GetRealStatus", {S::stepMode, S::terminated},
             [=](void* c) { double x; return status(fn->getRealStatus(c, fmi2LastSuccessfulTime, &x)); }},
            {"fmi2GetBooleanStatus", {S::stepMode, S::terminated},
             [=](void* c) { int x; return status(fn->getBooleanStatus(c, fmi2Terminated, &x)); }},
            // maxOutputDerivativeOrder="0", canInterpolateInputs="false", providesDirectionalDerivative="false":
            // allowed in no state.
            {"fmi2GetRealOutputDerivatives", {}, [=](void* c) {
                 int order = 1;
                 double x;
                 return status(fn->getRealOutputDerivatives(c, &anyReal.vr, 1, &order, &x));
             }},
            {"fmi2SetRealInputDerivatives", {}, [=](void* c) {
                 int order = 1;
                 double x = 0;
                 return status(fn->setRealInputDerivatives(c, &anyReal.vr, 1, &order, &x));
             }},
            {"fmi2GetDirectionalDerivative", {}, [=](void* c) {
                 double seed = 1, x;
                 return status(fn->getDirectionalDerivative(c, &anyReal.vr, 1, &anyReal.vr, 1, &seed, &x));
             }},
        };
    }
};

TEST_F(Fmi2Calls, EachCallIsRefusedWhereForbiddenAndSucceedsWhereAllowed) { checkCalls(calls()); }

void countMessage(fmi2ComponentEnvironment counter, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {
    ++*static_cast<int*>(counter);
}

TEST_F(Fmi2Calls, InstantiateRejectsBadArguments) {
    int messages = 0;
    fmi2CallbackFunctions callbacks{countMessage, nullptr, nullptr, nullptr, &messages};
    const std::string& uri = fmu().resourceUri();
    const auto refused = [&](const char* name, fmi2Type type, const char* guid, const char* location) {
        fmi2Component c = f().instantiate(name, type, guid, location, &callbacks, fmi2False, fmi2False);
        if (c != nullptr) f().freeInstance(c);
        return c == nullptr;
    };
    const char* guid = md().instantiationToken.c_str();
    EXPECT_TRUE(refused("", fmi2CoSimulation, guid, uri.c_str()));
    EXPECT_TRUE(refused(nullptr, fmi2CoSimulation, guid, uri.c_str()));
    EXPECT_TRUE(refused("x", fmi2CoSimulation, "{not-the-guid}", uri.c_str()));
    EXPECT_TRUE(refused("x", fmi2CoSimulation, nullptr, uri.c_str()));
    EXPECT_TRUE(refused("x", fmi2ModelExchange, guid, uri.c_str()));
    EXPECT_TRUE(refused("x", fmi2CoSimulation, guid, "http://example.org/resources"));
    EXPECT_EQ(f().instantiate("x", fmi2CoSimulation, guid, uri.c_str(), nullptr, fmi2False, fmi2False), nullptr);
    EXPECT_EQ(messages, 6);
    EXPECT_FALSE(refused("x", fmi2CoSimulation, guid, uri.c_str()));
}

TEST_F(Fmi2Calls, NullInstanceAndNullStatusOutputAreErrors) {
    const unsigned vr = 0;
    double value = 0;
    EXPECT_EQ(f().doStep(nullptr, startTime(), stepSize(), fmi2True), fmi2Error);
    EXPECT_EQ(f().getReal(nullptr, &vr, 1, &value), fmi2Error);
    auto instance = make("null-status");
    initialize(*instance);
    EXPECT_EQ(f().getRealStatus(instance->handle(), fmi2LastSuccessfulTime, nullptr), fmi2Error);
    EXPECT_NO_THROW(run(*instance, 0, 1));
}

}  // namespace
}  // namespace avcosim::conformance
