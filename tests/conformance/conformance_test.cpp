// The conformance checks both FMI versions share, written from the standards (FMI 2.0 §4.2,
// FMI 3.0 §2.3 and §4.2) and the model description only. The calls each version forbids in each
// state, and what only one version has, are in fmi2_calls_test.cpp and fmi3_calls_test.cpp.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <unistd.h>

#include "tests/conformance/conformance_fixture.hpp"
#include "master/importer/fmu.hpp"

namespace avcosim::conformance {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

bool finite(const Trajectory& t) {
    for (const double x : t)
        if (!std::isfinite(x)) return false;
    return true;
}

TEST_F(Conformance, NormalCallSequenceRunsTenSteps) {
    auto instance = make("normal");
    initialize(*instance);
    EXPECT_TRUE(finite(run(*instance, 0, 10)));
    double last = 0;
    ASSERT_EQ(instance->lastSuccessfulTime(&last), Status::ok);
    EXPECT_NEAR(last, startTime() + 10 * stepSize(), 1e-9 * stepSize());
    EXPECT_EQ(instance->terminate(), Status::ok);
}

// What an importer does with nothing but the description: start values as they are, the
// default experiment's grid t0 + k*h with the last step shortened to land on the stop time.
TEST_F(Conformance, DefaultExperimentRunsToItsStopTime) {
    ASSERT_TRUE(md().stopTime.has_value()) << "the description states no DefaultExperiment stopTime";
    const double t0 = startTime(), h = stepSize(), stop = *md().stopTime;
    auto instance = make("default-experiment");
    initialize(*instance);
    const auto steps = static_cast<long>(std::ceil((stop - t0) / h - 1e-9));
    for (long k = 0; k < steps; ++k) {
        const double t = t0 + static_cast<double>(k) * h;
        require(instance->doStep(t, std::min(h, stop - t)), "step " + std::to_string(k), *instance);
    }
    const Trajectory last = outputs(*instance, md());
    EXPECT_TRUE(finite(last));
    double reached = 0;
    ASSERT_EQ(instance->lastSuccessfulTime(&reached), Status::ok);
    EXPECT_NEAR(reached, stop, 1e-9 * h);
    RecordProperty("defaultExperimentSteps", std::to_string(steps));
    EXPECT_EQ(instance->terminate(), Status::ok);
}

TEST_F(Conformance, UnknownAndWronglyTypedValueReferencesAreErrors) {
    auto instance = make("references");
    initialize(*instance);
    unsigned maxVr = 0;
    std::map<Kind, std::set<unsigned>> byKind;
    for (const TestedVariable& v : md().variables) {
        maxVr = std::max(maxVr, v.valueReference);
        byKind[v.kind].insert(v.valueReference);
    }
    TestedInstance& c = *instance;
    const unsigned unknown = maxVr + 1000;
    double r = 0;
    int i = 0;
    bool b = false;
    const char* s = nullptr;
    EXPECT_EQ(c.getFloat64(&unknown, 1, &r), Status::error);
    EXPECT_EQ(c.getInt32(&unknown, 1, &i), Status::error);
    EXPECT_EQ(c.getBoolean(&unknown, 1, &b), Status::error);
    EXPECT_EQ(c.getString(&unknown, 1, &s), Status::error);
    EXPECT_EQ(c.setFloat64(&unknown, 1, &r), Status::error);
    EXPECT_EQ(c.setInt32(&unknown, 1, &i), Status::error);
    EXPECT_EQ(c.setBoolean(&unknown, 1, &b), Status::error);
    for (const auto& [kind, vrs] : byKind) {
        const unsigned vr = *vrs.begin();
        // FMI 2.0 numbers each type on its own, so a reference may name a variable of another type too.
        const auto usedBy = [&](Kind k) { return byKind.count(k) != 0 && byKind[k].count(vr) != 0; };
        if (!usedBy(Kind::Float64)) {
            EXPECT_EQ(c.getFloat64(&vr, 1, &r), Status::error) << vr;
        }
        if (!usedBy(Kind::Int32)) {
            EXPECT_EQ(c.getInt32(&vr, 1, &i), Status::error) << vr;
        }
        if (!usedBy(Kind::Boolean)) {
            EXPECT_EQ(c.getBoolean(&vr, 1, &b), Status::error) << vr;
        }
        if (!usedBy(Kind::String)) {
            EXPECT_EQ(c.getString(&vr, 1, &s), Status::error) << vr;
        }
    }
    EXPECT_NO_THROW(run(c, 0, 1));
}

TEST_F(Conformance, NullArgumentsAreErrorsNotCrashes) {
    auto instance = make("nulls");
    initialize(*instance);
    TestedInstance& c = *instance;
    const TestedVariable* real = anyFloat64(md());
    const unsigned vr = real != nullptr ? real->valueReference : 0;
    double value = 0;
    EXPECT_EQ(c.getFloat64(nullptr, 1, &value), Status::error);
    EXPECT_EQ(c.getFloat64(&vr, 1, nullptr), Status::error);
    EXPECT_EQ(c.setFloat64(nullptr, 1, &value), Status::error);
    EXPECT_EQ(c.setFloat64(&vr, 1, nullptr), Status::error);
    EXPECT_EQ(c.getFloat64(nullptr, 0, nullptr), Status::ok);
    EXPECT_EQ(c.getState(nullptr), Status::error);
    EXPECT_EQ(c.serializedStateSize(nullptr, nullptr), Status::error);
    const char* bogus[] = {"noSuchCategory"};
    EXPECT_EQ(c.setDebugLogging(true, 1, bogus), Status::error);
    EXPECT_EQ(c.setDebugLogging(true, 1, nullptr), Status::error);
    EXPECT_EQ(c.doStep(startTime() + 5 * stepSize(), stepSize()), Status::error);  // not the instance's time
    EXPECT_NO_THROW(run(c, 0, 1));
}

// A step that is not a finite positive length from a finite point is refused before the unit
// runs: no hang, no change (the next steps continue exactly as if it had not been asked).
TEST_F(Conformance, NonFiniteAndNonPositiveStepsAreRefusedAndChangeNothing) {
    auto reference = make("steps-reference");
    initialize(*reference);
    const Trajectory expected = run(*reference, 0, 3);

    auto instance = make("steps");
    initialize(*instance);
    Trajectory actual = run(*instance, 0, 1);
    const double t = startTime() + stepSize(), h = stepSize();
    for (const double bad : {nan, inf, -inf, -h, 0.0, -0.0}) {
        const std::size_t logged = instance->messages().size();
        EXPECT_EQ(instance->doStep(t, bad), Status::error) << "step size " << bad;
        EXPECT_GT(instance->messages().size(), logged) << "step size " << bad << " refused without a message";
    }
    for (const double bad : {nan, inf, -inf}) EXPECT_EQ(instance->doStep(bad, h), Status::error) << "from " << bad;
    const Trajectory rest = run(*instance, 1, 2);
    actual.insert(actual.end(), rest.begin(), rest.end());
    EXPECT_TRUE(bitIdentical(expected, actual));
}

TEST_F(Conformance, NonFiniteOrInconsistentExperimentTimesAreRefused) {
    auto instance = make("experiment");
    EXPECT_EQ(instance->enterInitializationMode(nan), Status::error);
    EXPECT_EQ(instance->enterInitializationMode(inf), Status::error);
    EXPECT_EQ(instance->enterInitializationMode(startTime(), startTime() - 1.0), Status::error);
    EXPECT_EQ(instance->enterInitializationMode(startTime(), nan), Status::error);
    // Refused calls left the instance before initialization: a proper one still works.
    EXPECT_NO_THROW(initialize(*instance));
}

// Refuses NaN and both infinities for the variable, each with a message.
void expectNonFiniteRefused(TestedInstance& instance, const TestedVariable& v) {
    const unsigned vr[] = {v.valueReference};
    for (const double bad : {nan, inf, -inf}) {
        const std::size_t logged = instance.messages().size();
        EXPECT_EQ(instance.setFloat64(vr, 1, &bad), Status::error) << v.name << " = " << bad;
        EXPECT_GT(instance.messages().size(), logged) << v.name << " = " << bad << " refused without a message";
    }
}

TEST_F(Conformance, NonFiniteRealValuesAreRejectedAndLeaveTheValue) {
    const auto reals = select([](const TestedVariable& v) {
        return v.kind == Kind::Float64 && (v.causality == "input" || v.causality == "parameter");
    });
    if (reals.empty()) GTEST_SKIP() << "no Float64 inputs or parameters";
    auto instance = make("nonfinite");
    for (const TestedVariable* v : reals) expectNonFiniteRefused(*instance, *v);  // before initialization
    initialize(*instance);
    const auto setOnCommandLine = [](const TestedVariable& v) {
        for (const auto& [name, value] : suiteOptions().starts)
            if (name == v.name) return true;
        return false;
    };
    for (const TestedVariable* v : reals) {
        const unsigned vr[] = {v->valueReference};
        double before[1], after[1];
        ASSERT_EQ(instance->getFloat64(vr, 1, before), Status::ok);
        if (v->causality == "parameter" && !setOnCommandLine(*v)) {
            EXPECT_EQ(before[0], std::stod(v->start.value())) << v->name << ": a refused value stuck";
        }
        if (v->causality == "parameter" && v->variability != "tunable") continue;  // may not be set at all now
        expectNonFiniteRefused(*instance, *v);
        ASSERT_EQ(instance->getFloat64(vr, 1, after), Status::ok);
        EXPECT_EQ(std::memcmp(before, after, sizeof before), 0) << v->name << " changed";
    }
    EXPECT_NO_THROW(run(*instance, 0, 2));
}

bool lockedAfterInitialization(const TestedVariable& v) {
    return v.causality == "output" || v.causality == "calculatedParameter" || v.causality == "local" ||
           v.causality == "independent" || v.variability == "constant" ||
           (v.causality == "parameter" && v.variability == "fixed");
}

// Sets a variable to the value it holds (a String to ""): whether the call is accepted is the point.
Status setToItself(TestedInstance& c, const TestedVariable& v) {
    const unsigned vr = v.valueReference;
    switch (v.kind) {
    case Kind::Float64: {
        double x = 0;
        c.getFloat64(&vr, 1, &x);
        return c.setFloat64(&vr, 1, &x);
    }
    case Kind::Int32: {
        int x = 0;
        c.getInt32(&vr, 1, &x);
        return c.setInt32(&vr, 1, &x);
    }
    case Kind::Boolean: {
        bool x = false;
        c.getBoolean(&vr, 1, &x);
        return c.setBoolean(&vr, 1, &x);
    }
    case Kind::String: {
        const char* x = "";
        c.getString(&vr, 1, &x);
        const std::string copy = x != nullptr ? x : "";
        const char* same = copy.c_str();
        return c.setString(&vr, 1, &same);
    }
    }
    return Status::error;
}

TEST_F(Conformance, OutputsAndFixedParametersCannotBeSetAfterInitialization) {
    auto instance = make("settable");
    initialize(*instance);
    int checked = 0;
    for (const TestedVariable& v : md().variables) {
        if (!lockedAfterInitialization(v)) continue;
        const std::size_t logged = instance->messages().size();
        EXPECT_EQ(setToItself(*instance, v), Status::error) << v.name << " (" << v.causality << ", " << v.variability
                                                            << ") was set after initialization";
        EXPECT_GT(instance->messages().size(), logged) << v.name;
        ++checked;
    }
    RecordProperty("lockedVariablesChecked", checked);
    EXPECT_NO_THROW(run(*instance, 0, 1));
}

TEST_F(Conformance, InputsAndTunableParametersCanBeSetAfterInitialization) {
    auto instance = make("tunable");
    initialize(*instance);
    int checked = 0;
    for (const TestedVariable& v : md().variables) {
        if (lockedAfterInitialization(v)) continue;
        EXPECT_EQ(setToItself(*instance, v), Status::ok) << v.name << " (" << v.causality << ", " << v.variability << ")";
        ++checked;
    }
    RecordProperty("settableVariablesChecked", checked);
    EXPECT_NO_THROW(run(*instance, 0, 1));
}

// Every unit resolves a file parameter the same way (fmi::Context::resourceFile): a name relative
// to resources/, the absolute path of the same file and its file: URI load the same file.
TEST_F(Conformance, FileParametersTakeRelativeNamesAbsolutePathsAndFileUris) {
    auto reference = make("files-reference");
    initialize(*reference);
    const Trajectory expected = run(*reference, 0, 10);
    int checked = 0;
    for (const TestedVariable& v : md().variables) {
        if (v.kind != Kind::String || v.causality != "parameter") continue;
        std::string value = v.start.value_or("");
        for (const auto& [name, given] : suiteOptions().starts)
            if (name == v.name) value = given;
        if (value.empty()) continue;
        std::filesystem::path file(value);
        if (file.is_relative()) file = suiteOptions().fmu->resourceDirectory() / file;
        if (!std::filesystem::is_regular_file(file)) continue;  // not a file name (e.g. a choice)
        std::string uri = importer::fileUri(file);  // percent-encoded, with the trailing '/' of a folder
        uri.pop_back();
        for (const std::string& spelling : {file.string(), uri}) {
            auto instance = make("files");
            Starts starts = suiteOptions().starts;
            starts.emplace_back(v.name, spelling);
            conformance::initialize(*instance, md(), starts);
            EXPECT_TRUE(bitIdentical(expected, run(*instance, 0, 10))) << v.name << " = " << spelling;
            ++checked;
        }
    }
    if (checked == 0) GTEST_SKIP() << "no String parameter names a file";
    RecordProperty("fileSpellingsChecked", checked);
}

TEST_F(Conformance, ResetThenSecondRunIsBitIdentical) {
    auto instance = make("reset");
    initialize(*instance);
    const Trajectory first = run(*instance, 0, 20);
    ASSERT_EQ(instance->reset(), Status::ok);
    initialize(*instance);
    EXPECT_TRUE(bitIdentical(first, run(*instance, 0, 20)));
}

TEST_F(Conformance, FmuStateRestoresARunExactly) {
    if (!md().canGetAndSetFMUState) GTEST_SKIP() << "canGetAndSetFMUState is false";
    auto instance = make("state");
    initialize(*instance);
    run(*instance, 0, 5);
    void* saved = nullptr;
    ASSERT_EQ(instance->getState(&saved), Status::ok);
    const Trajectory original = run(*instance, 5, 10);
    ASSERT_EQ(instance->setState(saved), Status::ok);
    EXPECT_TRUE(bitIdentical(original, run(*instance, 5, 10)));
    // The same state once more, after the instance has moved on again.
    ASSERT_EQ(instance->setState(saved), Status::ok);
    EXPECT_TRUE(bitIdentical(original, run(*instance, 5, 10)));
    ASSERT_EQ(instance->freeState(&saved), Status::ok);
    EXPECT_EQ(saved, nullptr);
    EXPECT_EQ(instance->setState(saved), Status::error);
}

TEST_F(Conformance, SerializedStateReproducesARunInAnotherInstance) {
    if (!md().canSerializeFMUState) GTEST_SKIP() << "canSerializeFMUState is false";
    auto source = make("serialize-source");
    initialize(*source);
    run(*source, 0, 5);
    void* saved = nullptr;
    ASSERT_EQ(source->getState(&saved), Status::ok);
    std::size_t size = 0;
    ASSERT_EQ(source->serializedStateSize(saved, &size), Status::ok);
    std::vector<char> bytes(size);
    ASSERT_EQ(source->serializeState(saved, bytes.data(), bytes.size()), Status::ok);
    EXPECT_EQ(source->serializeState(saved, bytes.data(), bytes.size() - 1), Status::error);  // buffer too small
    ASSERT_EQ(source->freeState(&saved), Status::ok);
    const Trajectory original = run(*source, 5, 10);

    auto target = make("serialize-target");
    initialize(*target);
    run(*target, 0, 2, 3.0);  // somewhere else entirely
    void* restored = nullptr;
    ASSERT_EQ(target->deserializeState(bytes.data(), bytes.size(), &restored), Status::ok);
    ASSERT_EQ(target->setState(restored), Status::ok);
    ASSERT_EQ(target->freeState(&restored), Status::ok);
    EXPECT_TRUE(bitIdentical(original, run(*target, 5, 10)));

    // Damaged bytes are refused.
    void* bad = nullptr;
    std::vector<char> damaged = bytes;
    damaged[0] ^= 0x5a;
    EXPECT_EQ(target->deserializeState(damaged.data(), damaged.size(), &bad), Status::error);
    EXPECT_EQ(target->deserializeState(bytes.data(), bytes.size() - 1, &bad), Status::error);
    EXPECT_EQ(bad, nullptr);
}

std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// Resident memory growth over `measured` cycles after `warmUp` ones (allocator pools settle first).
template <class Cycle>
double residentGrowthKiB(int warmUp, int measured, Cycle&& cycle) {
    for (int i = 0; i < warmUp; ++i) cycle();
    const std::size_t before = residentBytes();
    for (int i = 0; i < measured; ++i) cycle();
    const std::size_t after = residentBytes();
    return (static_cast<double>(after) - static_cast<double>(before)) / 1024.0;
}

TEST_F(Conformance, ThreeThousandInstantiateFreeCyclesDoNotGrow) {
    constexpr int measured = 2700;
    const double growthKiB = residentGrowthKiB(300, measured, [&] { make("cycle"); });
    RecordProperty("residentGrowthKiB", std::to_string(growthKiB));
    // A leak of 200 bytes per cycle would show as 527 KiB.
    EXPECT_LT(growthKiB, 512.0) << "resident memory grew by " << growthKiB << " KiB over " << measured << " cycles";
}

// The same with initialization in each cycle, so that the unit loads its resources and builds its
// model before it is freed. Fewer cycles: the large mu controllers take 10 to 20 ms to initialize
// (reading and preparing a design of 73 to 113 states), 3000 such cycles 30 to 60 s.
TEST_F(Conformance, InitializedInstancesAreFreedWithoutGrowth) {
    constexpr int measured = 270;
    const double growthKiB = residentGrowthKiB(30, measured, [&] {
        auto instance = make("initialized-cycle");
        initialize(*instance);
    });
    RecordProperty("residentGrowthKiB", std::to_string(growthKiB));
    // A leak of 2 KiB per cycle, less than any unit's model, would show as 540 KiB.
    EXPECT_LT(growthKiB, 512.0) << "resident memory grew by " << growthKiB << " KiB over " << measured << " cycles";
}

TEST_F(Conformance, TwoInstancesInOneProcessAreIndependent) {
    auto alone = make("alone");
    initialize(*alone);
    const Trajectory solo = run(*alone, 0, 15);

    auto a = make("a");
    auto b = make("b");
    initialize(*a);
    initialize(*b);
    Trajectory interleaved;
    for (int k = 0; k < 15; ++k) {
        const Trajectory stepA = run(*a, k, 1);
        run(*b, k, 1, -2.5);  // other inputs in the other instance
        interleaved.insert(interleaved.end(), stepA.begin(), stepA.end());
    }
    EXPECT_TRUE(bitIdentical(solo, interleaved));
}

}  // namespace
}  // namespace avcosim::conformance
