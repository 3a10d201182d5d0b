#include "tests/conformance/conformance_fixture.hpp"

namespace avcosim::conformance {

SuiteOptions& suiteOptions() {
    static SuiteOptions options;
    return options;
}

std::vector<const TestedVariable*> Conformance::select(bool (*keep)(const TestedVariable&)) const {
    std::vector<const TestedVariable*> chosen;
    for (const TestedVariable& v : md().variables)
        if (keep(v)) chosen.push_back(&v);
    return chosen;
}

void Conformance::enterInitialization(TestedInstance& instance) const {
    for (const auto& [name, value] : suiteOptions().starts) setStart(instance, md(), name, value);
    require(instance.enterInitializationMode(startTime()), "enter initialization mode", instance);
}

const TestedVariable* anyFloat64(const TestedDescription& md) {
    for (const TestedVariable& v : md.variables)
        if (v.kind == Kind::Float64) return &v;
    return nullptr;
}

namespace {

Probe probeOf(const TestedVariable* v) {
    Probe p;
    if (v == nullptr) return p;
    p.vr = v->valueReference;
    p.n = 1;
    const std::string start = v->start.value_or("0");
    switch (v->kind) {
    case Kind::Float64: p.real = std::stod(start); break;
    case Kind::Int32: p.integer = std::stoi(start); break;
    case Kind::Boolean: p.boolean = start == "true" || start == "1"; break;
    case Kind::String: p.text = start; break;
    }
    return p;
}

}  // namespace

Probe settableProbe(const TestedDescription& md, Kind kind) {
    for (const TestedVariable& v : md.variables)
        if (v.kind == kind && (v.causality == "input" || (v.causality == "parameter" && v.variability == "tunable")))
            return probeOf(&v);
    return {};
}

Probe readableProbe(const TestedDescription& md, Kind kind) {
    for (const TestedVariable& v : md.variables)
        if (v.kind == kind && v.start) return probeOf(&v);
    return {};
}

const char* nameOf(Reached state) {
    switch (state) {
    case Reached::instantiated: return "instantiated";
    case Reached::initializationMode: return "initialization mode";
    case Reached::stepMode: return "step mode";
    case Reached::terminated: return "terminated";
    }
    return "?";
}

std::unique_ptr<TestedInstance> CallTable::reach(Reached state) const {
    auto instance = make(std::string("state-") + nameOf(state));
    if (state == Reached::instantiated) return instance;
    enterInitialization(*instance);
    if (state == Reached::initializationMode) return instance;
    require(instance->exitInitializationMode(), "exit initialization mode", *instance);
    if (state == Reached::terminated) require(instance->terminate(), "terminate", *instance);
    return instance;
}

void CallTable::checkCalls(const std::vector<Call>& calls) const {
    for (const Reached state : {Reached::instantiated, Reached::initializationMode, Reached::stepMode, Reached::terminated}) {
        auto instance = reach(state);
        for (const Call& call : calls) {
            if (call.allowed.count(state) != 0) continue;
            const std::size_t before = instance->messages().size();
            EXPECT_EQ(call.invoke(instance->handle()), Status::error) << call.function << " in " << nameOf(state);
            EXPECT_GT(instance->messages().size(), before) << call.function << " in " << nameOf(state) << " logged nothing";
        }
        if (state == Reached::stepMode) {
            EXPECT_NO_THROW(run(*instance, 0, 1)) << "after the refused calls";
        }
        for (const Call& call : calls) {
            if (call.allowed.count(state) == 0) continue;
            auto fresh = reach(state);
            EXPECT_EQ(call.invoke(fresh->handle()), Status::ok) << call.function << " in " << nameOf(state);
        }
    }
}

::testing::AssertionResult bitIdentical(const Trajectory& a, const Trajectory& b) {
    const std::string difference = firstDifference(a, b);
    if (difference.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << difference;
}

}  // namespace avcosim::conformance
