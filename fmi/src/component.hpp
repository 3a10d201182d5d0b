// One FMU instance: the unit object, its registered variables and everything the standard asks
// of the layer around it (state, time, logging, value access, FMU state). The fmi2* entry points
// (fmi2_functions.cpp) check the calling state and turn exceptions into status codes; this class
// does the work.
//
// Error policy:
// - a call that is rejected before it changes anything (wrong state, bad argument, unknown value
//   reference, NaN/Inf for a Real, a variable that may not be set now) throws CallRejected:
//   fmi2Error, logged, and the instance keeps its state and values;
// - a failure of the unit (UnitError or any other exception) puts the instance into the error
//   state; StepDiscarded into stepFailed (fmi2Discard); std::bad_alloc into fatal.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

#include "avcosim/fmi/call_state.hpp"
#include "avcosim/fmi/fmi2_abi.h"
#include "avcosim/fmi/unit.hpp"

namespace avcosim::fmi {

struct CallRejected : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Serialized FMU state; fmi2FMUstate points to one of these.
struct Snapshot {
    std::vector<char> bytes;
};

class Component final : public Context {
public:
    // Throws UnitError if the unit's registration is invalid.
    Component(std::string instanceName, std::string resourceDirectory, const fmi2CallbackFunctions& callbacks,
              bool loggingOn);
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
    void logStatus(fmi2Status status, const std::string& message) const;

    Phase phase() const { return phase_; }
    void enterPhase(Phase phase) { phase_ = phase; }

    void setDebugLogging(bool loggingOn, std::size_t nCategories, const fmi2String categories[]);
    void setupExperiment(bool toleranceDefined, double tolerance, double startTime, bool stopTimeDefined,
                         double stopTime);
    void enterInitializationMode();
    void exitInitializationMode();
    void terminate();
    void reset();

    void getReal(const fmi2ValueReference vr[], std::size_t n, fmi2Real values[]);
    void getInteger(const fmi2ValueReference vr[], std::size_t n, fmi2Integer values[]);
    void getBoolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean values[]);
    void getString(const fmi2ValueReference vr[], std::size_t n, fmi2String values[]);
    void setReal(const fmi2ValueReference vr[], std::size_t n, const fmi2Real values[]);
    void setInteger(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer values[]);
    void setBoolean(const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean values[]);
    void setString(const fmi2ValueReference vr[], std::size_t n, const fmi2String values[]);

    // fmi2OK, or fmi2Discard when the unit threw StepDiscarded (instance then in stepFailed).
    fmi2Status doStep(double currentCommunicationPoint, double communicationStepSize);
    double lastSuccessfulTime() const { return lastSuccessfulTime_; }

    // FMU state (component_state.cpp).
    Snapshot* saveSnapshot(Snapshot* reuse);
    void restoreSnapshot(const Snapshot* snapshot);
    void freeSnapshot(Snapshot* snapshot);
    // Throws CallRejected unless `state` is a live snapshot of this instance.
    const Snapshot& checkedSnapshot(const void* state) const;
    Snapshot* adoptSerialized(const char* bytes, std::size_t size);

    const UnitInfo& info() const { return info_; }

private:
    enum class UnitState : std::uint8_t { fresh, initialized, stale };

    // A fresh unit object (constructor start values); optionally copy the current values into it.
    void rebuildUnit(bool keepValues);
    void ensureUnitInitialized();
    void refreshOutputs();
    const Variable& variable(fmi2ValueReference vr, Type type) const;
    const Variable& settable(fmi2ValueReference vr, Type type) const;
    void afterSet();
    template <class Member, class FmiValue>
    void getValues(const fmi2ValueReference vr[], std::size_t n, FmiValue values[], Type type);
    template <class Member, class FmiValue>
    void setValues(const fmi2ValueReference vr[], std::size_t n, const FmiValue values[], Type type);

    struct Decoded;
    Decoded decode(const char* bytes, std::size_t size) const;
    void applyValues(const Decoded& decoded);
    bool sameFixedValues(const Decoded& decoded) const;

    std::string instanceName_;
    std::string resourceDirectory_;
    fmi2CallbackFunctions callbacks_;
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
