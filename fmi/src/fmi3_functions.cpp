// The FMI 3.0 entry points of a Co-Simulation FMU without Event Mode, clocks, structural
// parameters or array variables. Each one checks the instance pointer and the calling state
// (call_state.hpp, allowed3), runs the Component method, and maps every exception to a status with
// a log message (guarded_call.hpp): the same checks and error behaviour as the FMI 2.0 entry
// points. Functions of interface types or capabilities this FMU does not offer are exported too,
// so that an importer resolving every symbol finds them, and refuse with fmi3Error saying why.
#define AVCOSIM_FMI3_EXPORT
#include "fmi/fmi3_abi.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>

#include "fmi/resource_uri.hpp"
#include "fmi/src/component.hpp"
#include "fmi/src/guarded_call.hpp"
#include "fmi/src/log_message.hpp"

using namespace avcosim::fmi;

namespace {

template <class Body>
fmi3Status guarded(fmi3Instance instance, const char* function, PhaseMask allowedPhases, Body&& body) {
    if (instance == nullptr) return fmi3Error;  // no instance, so no logger to tell
    Component& component = *static_cast<Component*>(instance);
    return toFmi3(guardedCall(component, function, allowedPhases, [&]() -> Status {
        if constexpr (std::is_void_v<decltype(body(component))>) {
            body(component);
            return Status::ok;
        } else {
            return body(component);
        }
    }));
}

// A function this FMU offers in no state: it says which part of its description rules it out.
fmi3Status refused(fmi3Instance instance, const char* function, const char* capability) {
    return guarded(instance, function, allowed3::anyLiving, [&](Component&) { unsupported(capability); });
}

constexpr const char* noEventMode = "hasEventMode=\"false\"";
constexpr const char* noClocks = "no Clock variables";
constexpr const char* coSimulationOnly = "only a <CoSimulation> element, no <ModelExchange>";

// Every variable here is a scalar, so the serialized values number exactly the references
// (§2.2.6.2: nValues is there for memory safety).
void requireScalarCount(std::size_t nValueReferences, std::size_t nValues) {
    if (nValues != nValueReferences)
        throw CallRejected("nValues = " + std::to_string(nValues) + " but the " + std::to_string(nValueReferences) +
                           " value references name " + std::to_string(nValueReferences) +
                           " scalar values (this FMU has no array variables)");
}

// Accessors of a type no variable of this FMU has: an empty call succeeds, any reference is wrong.
template <class Values>
fmi3Status noVariablesOfType(fmi3Instance instance, const char* function, PhaseMask allowedPhases,
                             const char* typeName, const fmi3ValueReference vr[], std::size_t nvr, Values values,
                             std::size_t nValues) {
    return guarded(instance, function, allowedPhases, [&](Component& u) {
        if (nvr > 0 && (vr == nullptr || values == nullptr))
            throw CallRejected("nValueReferences = " + std::to_string(nvr) + " but an array is null");
        requireScalarCount(nvr, nValues);
        if (nvr > 0) throw CallRejected(u.describeReference(vr[0]) + ", not " + typeName);
    });
}

bool blank(const char* text) {
    return std::all_of(text, text + std::strlen(text), [](unsigned char c) { return std::isspace(c) != 0; });
}

// resourcePath is an absolute native path with a trailing separator (§2.3.1); earlier FMI 3.0
// importers passed a file: URI, which is read the FMI 2.0 way. Returns it without the separator.
std::string resourceDirectory(const char* resourcePath) {
    if (isFileUri(resourcePath)) return pathFromFileUri(resourcePath);
    std::string path = resourcePath;
    if (!std::filesystem::path(path).is_absolute())
        throw std::invalid_argument(std::string("resourcePath '") + resourcePath + "' is not an absolute path");
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    return path;
}

// An instantiation this FMU cannot honour: the reason goes to the logger, the importer gets NULL.
fmi3Instance failedInstantiation(fmi3LogMessageCallback logMessage, fmi3InstanceEnvironment environment,
                                 const char* function, const std::string& why) {
    fmi3LogSink(logMessage, environment)->send(Status::error, categoryForStatus(Status::error),
                                               std::string(function) + ": " + why);
    return nullptr;
}

}  // namespace

extern "C" {

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    return guarded(instance, "fmi3SetDebugLogging", allowed3::setDebugLogging,
                   [&](Component& u) { u.setDebugLogging(loggingOn, nCategories, categories); });
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean /*visible*/, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean /*earlyReturnAllowed: never used*/,
                                         const fmi3ValueReference /*requiredIntermediateVariables*/[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback /*intermediateUpdate: never called*/) {
    const auto fail = [&](const std::string& why) {
        return failedInstantiation(logMessage, instanceEnvironment, "fmi3InstantiateCoSimulation", why);
    };
    try {
        if (instanceName == nullptr || blank(instanceName)) return fail("instanceName is empty");
        const UnitInfo info = avcosimUnitInfo();
        if (instantiationToken == nullptr || info.guid != instantiationToken)
            return fail(std::string("instantiationToken '") + (instantiationToken != nullptr ? instantiationToken : "(null)") +
                        "' does not match '" + info.guid + "' of " + info.modelIdentifier);
        if (eventModeUsed) return fail("eventModeUsed is true, but this FMU has no Event Mode (hasEventMode=\"false\")");
        if (nRequiredIntermediateVariables > 0)
            return fail(std::to_string(nRequiredIntermediateVariables) +
                        " intermediate variables requested, but no variable has intermediateUpdate=\"true\"");
        if (resourcePath == nullptr && info.needsResources)
            return fail("resourcePath is NULL, but " + info.modelIdentifier + " reads its defaults from its resources/ folder");
        std::string resources = resourcePath != nullptr ? resourceDirectory(resourcePath) : std::string();
        return new Component(FmiVersion::fmi3, instanceName, std::move(resources),
                             fmi3LogSink(logMessage, instanceEnvironment), loggingOn);
    } catch (const std::exception& e) {
        return fail(e.what());
    } catch (...) {
        return fail("unknown exception while creating the unit");
    }
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    return failedInstantiation(logMessage, instanceEnvironment, "fmi3InstantiateModelExchange",
                               std::string("this FMU implements Co-Simulation only (") + coSimulationOnly + ")");
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback,
                                               fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback) {
    return failedInstantiation(logMessage, instanceEnvironment, "fmi3InstantiateScheduledExecution",
                               "this FMU implements Co-Simulation only (no <ScheduledExecution> element)");
}

void fmi3FreeInstance(fmi3Instance instance) { delete static_cast<Component*>(instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    return guarded(instance, "fmi3EnterInitializationMode", allowed3::enterInitializationMode, [&](Component& u) {
        u.setupExperiment(toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
        u.enterInitializationMode();
    });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    return guarded(instance, "fmi3ExitInitializationMode", allowed3::exitInitializationMode,
                   [](Component& u) { u.exitInitializationMode(); });
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    return guarded(instance, "fmi3Terminate", allowed3::terminate, [](Component& u) { u.terminate(); });
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    return guarded(instance, "fmi3Reset", allowed3::reset, [](Component& u) { u.reset(); });
}

// The types the units use: Float64 (Real), Int32 (Integer), Boolean, String.
#define AVCOSIM_FMI3_UNIT_TYPE(Name, T, Kind)                                                                    \
    fmi3Status fmi3Get##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, T values[],      \
                             size_t nValues) {                                                                   \
        return guarded(instance, "fmi3Get" #Name, allowed3::getValues, [&](Component& u) {                      \
            requireScalarCount(nvr, nValues);                                                                    \
            u.get##Kind(vr, nvr, values);                                                                        \
        });                                                                                                      \
    }                                                                                                            \
    fmi3Status fmi3Set##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const T values[], \
                             size_t nValues) {                                                                   \
        return guarded(instance, "fmi3Set" #Name, allowed3::setValues, [&](Component& u) {                      \
            requireScalarCount(nvr, nValues);                                                                    \
            u.set##Kind(vr, nvr, values);                                                                        \
        });                                                                                                      \
    }
AVCOSIM_FMI3_UNIT_TYPE(Float64, fmi3Float64, Real)
AVCOSIM_FMI3_UNIT_TYPE(Int32, fmi3Int32, Integer)
AVCOSIM_FMI3_UNIT_TYPE(Boolean, fmi3Boolean, Boolean)
AVCOSIM_FMI3_UNIT_TYPE(String, fmi3String, String)
#undef AVCOSIM_FMI3_UNIT_TYPE

// The types no unit uses: an empty call succeeds in the states where the type could be accessed.
#define AVCOSIM_FMI3_UNUSED_TYPE(Name, T)                                                                      \
    fmi3Status fmi3Get##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, T values[],    \
                             size_t nValues) {                                                                 \
        return noVariablesOfType(instance, "fmi3Get" #Name, allowed3::getValues, #Name, vr, nvr, values, nValues); \
    }                                                                                                          \
    fmi3Status fmi3Set##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const T values[], \
                             size_t nValues) {                                                                 \
        return noVariablesOfType(instance, "fmi3Set" #Name, allowed3::setValues, #Name, vr, nvr, values, nValues); \
    }
AVCOSIM_FMI3_UNUSED_TYPE(Float32, fmi3Float32)
AVCOSIM_FMI3_UNUSED_TYPE(Int8, fmi3Int8)
AVCOSIM_FMI3_UNUSED_TYPE(UInt8, fmi3UInt8)
AVCOSIM_FMI3_UNUSED_TYPE(Int16, fmi3Int16)
AVCOSIM_FMI3_UNUSED_TYPE(UInt16, fmi3UInt16)
AVCOSIM_FMI3_UNUSED_TYPE(UInt32, fmi3UInt32)
AVCOSIM_FMI3_UNUSED_TYPE(Int64, fmi3Int64)
AVCOSIM_FMI3_UNUSED_TYPE(UInt64, fmi3UInt64)
#undef AVCOSIM_FMI3_UNUSED_TYPE

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t /*valueSizes*/[],
                         fmi3Binary values[], size_t nValues) {
    return noVariablesOfType(instance, "fmi3GetBinary", allowed3::getValues, "Binary", vr, nvr, values, nValues);
}
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         const size_t /*valueSizes*/[], const fmi3Binary values[], size_t nValues) {
    return noVariablesOfType(instance, "fmi3SetBinary", allowed3::setValues, "Binary", vr, nvr, values, nValues);
}
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Clock[]) {
    return refused(instance, "fmi3GetClock", noClocks);
}
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Clock[]) {
    return refused(instance, "fmi3SetClock", noClocks);
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t*) {
    return refused(instance, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies=\"false\"");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t[], fmi3ValueReference[],
                                       size_t[], fmi3DependencyKind[], size_t) {
    return refused(instance, "fmi3GetVariableDependencies", "providesPerElementDependencies=\"false\"");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* state) {
    return guarded(instance, "fmi3GetFMUState", allowed3::fmuState, [&](Component& u) { u.getFmuState(state); });
}
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state) {
    return guarded(instance, "fmi3SetFMUState", allowed3::fmuState, [&](Component& u) { u.setFmuState(state); });
}
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* state) {
    return guarded(instance, "fmi3FreeFMUState", allowed3::fmuState, [&](Component& u) { u.freeFmuState(state); });
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t* size) {
    return guarded(instance, "fmi3SerializedFMUStateSize", allowed3::fmuState, [&](Component& u) {
        requireOut(size, "size");
        *size = u.serializedFmuStateSize(state);
    });
}
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte serializedState[], size_t size) {
    return guarded(instance, "fmi3SerializeFMUState", allowed3::fmuState,
                   [&](Component& u) { u.serializeFmuState(state, serializedState, size); });
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState* state) {
    return guarded(instance, "fmi3DeserializeFMUState", allowed3::fmuState, [&](Component& u) {
        requireOut(state, "FMUState");
        *state = u.deserializeFmuState(serializedState, size);
    });
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[], size_t, fmi3Float64[],
                                        size_t) {
    return refused(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives=\"false\"");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                    const fmi3ValueReference[], size_t, const fmi3Float64[], size_t, fmi3Float64[],
                                    size_t) {
    return refused(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives=\"false\"");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return refused(instance, "fmi3EnterConfigurationMode", "no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return refused(instance, "fmi3ExitConfigurationMode", "no structural parameters");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Float64[],
                                  fmi3IntervalQualifier[]) {
    return refused(instance, "fmi3GetIntervalDecimal", noClocks);
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                   fmi3UInt64[], fmi3IntervalQualifier[]) {
    return refused(instance, "fmi3GetIntervalFraction", noClocks);
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3Float64[]) {
    return refused(instance, "fmi3GetShiftDecimal", noClocks);
}
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, fmi3UInt64[], fmi3UInt64[]) {
    return refused(instance, "fmi3GetShiftFraction", noClocks);
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
    return refused(instance, "fmi3SetIntervalDecimal", noClocks);
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                   const fmi3UInt64[]) {
    return refused(instance, "fmi3SetIntervalFraction", noClocks);
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Float64[]) {
    return refused(instance, "fmi3SetShiftDecimal", noClocks);
}
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3UInt64[],
                                const fmi3UInt64[]) {
    return refused(instance, "fmi3SetShiftFraction", noClocks);
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) { return refused(instance, "fmi3EnterEventMode", noEventMode); }
fmi3Status fmi3EnterStepMode(fmi3Instance instance) { return refused(instance, "fmi3EnterStepMode", noEventMode); }
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    return refused(instance, "fmi3EvaluateDiscreteStates", noEventMode);
}
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Boolean*, fmi3Float64*) {
    return refused(instance, "fmi3UpdateDiscreteStates", noEventMode);
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    return refused(instance, "fmi3EnterContinuousTimeMode", coSimulationOnly);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
    return refused(instance, "fmi3CompletedIntegratorStep", coSimulationOnly);
}
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64) { return refused(instance, "fmi3SetTime", coSimulationOnly); }
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64[], size_t) {
    return refused(instance, "fmi3SetContinuousStates", coSimulationOnly);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64[], size_t) {
    return refused(instance, "fmi3GetContinuousStateDerivatives", coSimulationOnly);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64[], size_t) {
    return refused(instance, "fmi3GetEventIndicators", coSimulationOnly);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64[], size_t) {
    return refused(instance, "fmi3GetContinuousStates", coSimulationOnly);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64[], size_t) {
    return refused(instance, "fmi3GetNominalsOfContinuousStates", coSimulationOnly);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t*) {
    return refused(instance, "fmi3GetNumberOfEventIndicators", coSimulationOnly);
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t*) {
    return refused(instance, "fmi3GetNumberOfContinuousStates", coSimulationOnly);
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference[], size_t, const fmi3Int32[],
                                    fmi3Float64[], size_t) {
    return refused(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder=\"0\"");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean /*noSetFMUStatePriorToCurrentPoint*/, fmi3Boolean* eventHandlingNeeded,
                      fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
    const fmi3Status status = guarded(instance, "fmi3DoStep", allowed3::doStep, [&](Component& u) {
        requireOut(eventHandlingNeeded, "eventHandlingNeeded");
        requireOut(terminateSimulation, "terminateSimulation");
        requireOut(earlyReturn, "earlyReturn");
        requireOut(lastSuccessfulTime, "lastSuccessfulTime");
        return u.doStep(currentCommunicationPoint, communicationStepSize);
    });
    // Written whatever the status (§4.2.1): no events without Event Mode, never an early return,
    // and the time the instance stands at (the step's start after a discarded or refused step).
    if (eventHandlingNeeded != nullptr) *eventHandlingNeeded = fmi3False;
    if (terminateSimulation != nullptr) *terminateSimulation = fmi3False;
    if (earlyReturn != nullptr) *earlyReturn = fmi3False;
    if (lastSuccessfulTime != nullptr && instance != nullptr)
        *lastSuccessfulTime = static_cast<Component*>(instance)->lastSuccessfulTime();
    return status;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference, fmi3Float64) {
    return refused(instance, "fmi3ActivateModelPartition", "no <ScheduledExecution> element");
}

}  // extern "C"
