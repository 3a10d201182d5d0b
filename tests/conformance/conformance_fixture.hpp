// Shared set-up of the conformance suite: the FMU under test (FMI 2.0 or 3.0), the start values
// from the command line, and runs driven only by what the model description says.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <set>
#include <string>

#include "tests/conformance/drive.hpp"
#include "tests/conformance/tested_fmu.hpp"

namespace avcosim::conformance {

struct SuiteOptions {
    std::shared_ptr<TestedFmu> fmu;
    Starts starts;  // NAME=VALUE from the command line
};
SuiteOptions& suiteOptions();

class Conformance : public ::testing::Test {
protected:
    const TestedDescription& md() const { return suiteOptions().fmu->description(); }
    std::unique_ptr<TestedInstance> make(const std::string& name) const { return suiteOptions().fmu->instantiate(name); }
    double startTime() const { return md().startTime; }
    double stepSize() const { return md().stepSize; }
    std::vector<const TestedVariable*> select(bool (*keep)(const TestedVariable&)) const;

    void initialize(TestedInstance& instance) const { conformance::initialize(instance, md(), suiteOptions().starts); }
    // Enters initialization mode with the command-line start values set, and stays there.
    void enterInitialization(TestedInstance& instance) const;
    Trajectory run(TestedInstance& instance, int first, int count, double amplitude = 1.0) const {
        return conformance::run(instance, md(), first, count, amplitude);
    }
};

// A Float64 variable to pass to accessors when any one will do (nullptr if the unit has none).
const TestedVariable* anyFloat64(const TestedDescription& md);

// What the call tables pass to the accessors of one type: a variable and its start value, or
// nothing (n = 0) when the unit has no suitable variable of that type.
struct Probe {
    unsigned vr = 0;
    std::size_t n = 0;
    double real = 0.0;
    int integer = 0;
    bool boolean = false;
    std::string text;
};
// A variable that may be set in every state that allows setting: an input or a tunable parameter.
Probe settableProbe(const TestedDescription& md, Kind kind);
// A variable with a start value, so readable even before initialization in FMI 3.0.
Probe readableProbe(const TestedDescription& md, Kind kind);

// The calling states the suite reaches with successful calls (FMI 3.0's Step Mode is FMI 2.0's
// stepComplete).
enum class Reached { instantiated, initializationMode, stepMode, terminated };
const char* nameOf(Reached state);

struct Call {
    const char* function;
    std::set<Reached> allowed;  // from the version's state machine, for this FMU's capabilities
    std::function<Status(void* handle)> invoke;
};

class CallTable : public Conformance {
protected:
    std::unique_ptr<TestedInstance> reach(Reached state) const;
    // In every state: each forbidden call returns an error with a message and changes nothing
    // (a step still runs in Step Mode afterwards); each allowed one, on an instance freshly
    // brought to that state, returns OK.
    void checkCalls(const std::vector<Call>& calls) const;
};

::testing::AssertionResult bitIdentical(const Trajectory& a, const Trajectory& b);

}  // namespace avcosim::conformance
