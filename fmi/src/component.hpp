// One FMU instance: the unit object, its registered variables and everything the standard asks
// of the layer around it (state, time, logging, value access, FMU state), for FMI 2.0 and 3.0
// alike. The entry points (fmi2_functions.cpp, fmi3_functions.cpp) check the calling state and
// turn exceptions into status codes; this class does the work.
//
// Error policy, the same in both versions:
// - a call that is rejected before it changes anything (wrong state, bad argument, unknown value
//   reference, NaN/Inf for a Real, a variable that may not be set now) throws CallRejected:
//   fmi2Error / fmi3Error, logged, and the instance keeps its state and values (FMI 3.0 lets
//   the importer restore or reset after fmi3Error; here neither is needed);
// - a failure of the unit (UnitError or any other exception) puts the instance into the error
//   state; std::bad_alloc into fatal;
// - StepDiscarded gives fmi2Discard / fmi3Discard at the step's start time: FMI 2.0 then enters
//   stepFailed (a retry needs a state restore), FMI 3.0 stays in Step Mode (§2.2.4).
//
// In FMI 3.0 the instance also exposes the independent variable "time" (§2.4.7.4), declared
// after the unit's variables so that both versions share every other value reference.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include "fmi/call_state.hpp"
#include "fmi/unit.hpp"
#include "fmi/src/log_message.hpp"

namespace avcosim::fmi {

struct CallRejected : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Both versions hand value references over as 32-bit unsigned integers.
using ValueReference = std::uint32_t;
static_assert(std::is_same_v<ValueReference, fmi2ValueReference> && std::is_same_v<ValueReference, fmi3ValueReference>);

// Serialized FMU state; fmi2FMUstate and fmi3FMUState point to one of these.
struct Snapshot {
    std::vector<char> bytes;
};

class Component final : public Context {
public:
    // Throws UnitError if the unit's registration is invalid.
    Component(FmiVersion version, std::string instanceName, std::string resourceDirectory,
              std::unique_ptr<LogSink> sink, bool loggingOn);
    ~Component() override;
    Component(const Component&) = delete;
    Component& operator=(const Component&) = delete;

    // Context
    const std::string& resourceDirectory() const override { return resourceDirectory_; }
    const std::string& instanceName() const override { return instanceName_; }
    void log(const char* category, const std::string& message) const override;
    std::optional<double> tolerance() const override {
        return toleranceDefined_ ? std::optional<double>(tolerance_) : std::nullopt;
    }

    // Messages of the layer itself, filed under the standard's category for the status.
    void logStatus(Status status, const std::string& message) const;

    FmiVersion version() const { return version_; }
    Phase phase() const { return phase_; }
    std::string_view phaseName() const { return fmi::phaseName(phase_, version_); }
    void enterPhase(Phase phase) { phase_ = phase; }

    void setDebugLogging(bool loggingOn, std::size_t nCategories, const char* const categories[]);
    void setupExperiment(bool toleranceDefined, double tolerance, double startTime, bool stopTimeDefined,
                         double stopTime);
    void enterInitializationMode();
    void exitInitializationMode();
    void terminate();
    void reset();

    // Booleans cross as int (fmi2Boolean) or bool (fmi3Boolean); strings as const char*.
    void getReal(const ValueReference vr[], std::size_t n, double values[]);
    void getInteger(const ValueReference vr[], std::size_t n, std::int32_t values[]);
    void getBoolean(const ValueReference vr[], std::size_t n, int values[]);
    void getBoolean(const ValueReference vr[], std::size_t n, bool values[]);
    void getString(const ValueReference vr[], std::size_t n, const char* values[]);
    void setReal(const ValueReference vr[], std::size_t n, const double values[]);
    void setInteger(const ValueReference vr[], std::size_t n, const std::int32_t values[]);
    void setBoolean(const ValueReference vr[], std::size_t n, const int values[]);
    void setBoolean(const ValueReference vr[], std::size_t n, const bool values[]);
    void setString(const ValueReference vr[], std::size_t n, const char* const values[]);
    // "value reference 7 is 'u' of type Real", or that it is unknown: for refusing an access
    // through a type this unit does not use.
    std::string describeReference(ValueReference vr) const;

    // Status::ok, or Status::discard when the unit threw StepDiscarded.
    Status doStep(double currentCommunicationPoint, double communicationStepSize);
    double lastSuccessfulTime() const { return lastSuccessfulTime_; }

    // FMU state (component_state.cpp), shaped as both versions' Get/Set/Free/Serialize calls
    // take it. A state pointer must be one this instance handed out and has not freed, and every
    // out-pointer non-null; otherwise CallRejected.
    void getFmuState(void** state);  // overwrites *state when it already holds a state
    void setFmuState(const void* state);
    void freeFmuState(void** state);  // *state null: nothing to do
    std::size_t serializedFmuStateSize(const void* state) const;
    void serializeFmuState(const void* state, void* bytes, std::size_t size) const;
    void* deserializeFmuState(const void* bytes, std::size_t size);

    const UnitInfo& info() const { return info_; }

private:
    enum class UnitState : std::uint8_t { fresh, initialized, stale };

    // A fresh unit object (constructor start values); optionally copy the current values into it.
    void rebuildUnit(bool keepValues);
    void ensureUnitInitialized();
    void refreshOutputs();
    const Variable& variable(ValueReference vr, Type type) const;
    const Variable& readable(ValueReference vr, Type type) const;
    const Variable& settable(ValueReference vr, Type type) const;
    void afterSet();
    template <class Member, class FmiValue>
    void getValues(const ValueReference vr[], std::size_t n, FmiValue values[], Type type);
    template <class Member, class FmiValue>
    void setValues(const ValueReference vr[], std::size_t n, const FmiValue values[], Type type);

    Snapshot* saveSnapshot(Snapshot* reuse);
    void restoreSnapshot(const Snapshot* snapshot);
    const Snapshot& checkedSnapshot(const void* state) const;
    struct Decoded;
    Decoded decode(const char* bytes, std::size_t size) const;
    void applyValues(const Decoded& decoded);
    bool sameFixedValues(const Decoded& decoded) const;

    FmiVersion version_;
    std::string instanceName_;
    std::string resourceDirectory_;
    std::unique_ptr<LogSink> sink_;
    UnitInfo info_;
    std::vector<std::string> categories_;
    std::vector<char> categoryEnabled_;  // parallel to categories_
    std::size_t logAllIndex_ = 0;
    bool loggingOn_ = false;

    std::unique_ptr<Unit> unit_;
    Registry registry_;
    UnitState unitState_ = UnitState::fresh;
    bool outputsStale_ = false;

    Phase phase_ = Phase::instantiated;
    double startTime_ = 0.0;
    double stopTime_ = 0.0;
    bool stopTimeDefined_ = false;
    double tolerance_ = 0.0;
    bool toleranceDefined_ = false;
    double time_ = 0.0;
    double lastSuccessfulTime_ = 0.0;

    std::unordered_set<Snapshot*> snapshots_;
};

}  // namespace avcosim::fmi
