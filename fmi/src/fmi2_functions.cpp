// The FMI 2.0 Co-Simulation entry points. Each one checks the instance pointer and the calling
// state, runs the Component method, and maps every exception to a status with a log message:
// nothing thrown by a unit crosses the C boundary.
#define AVCOSIM_FMI2_EXPORT
#include "fmi/fmi2_abi.h"

#include <cstring>
#include <new>
#include <string>
#include <type_traits>

#include "fmi/resource_uri.hpp"
#include "fmi/src/component.hpp"
#include "fmi/src/guarded_call.hpp"
#include "fmi/src/log_message.hpp"

using namespace avcosim::fmi;

namespace {

template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, PhaseMask allowedPhases, Body&& body) {
    if (c == nullptr) return fmi2Error;  // no instance, so no logger to tell
    Component& component = *static_cast<Component*>(c);
    return toFmi2(guardedCall(component, function, allowedPhases, [&]() -> Status {
        if constexpr (std::is_void_v<decltype(body(component))>) {
            body(component);
            return Status::ok;
        } else if constexpr (std::is_same_v<decltype(body(component)), Status>) {
            return body(component);
        } else {
            return static_cast<Status>(body(component));  // an fmi2Status
        }
    }));
}

// Status kinds this FMU cannot answer: the standard's answer is fmi2Discard.
fmi2Status noSuchStatus(Component& component, const char* function, fmi2StatusKind kind) {
    component.logStatus(Status::discard, std::string(function) + ": status kind " + std::to_string(kind) +
                                         " is not available (steps here are synchronous)");
    return fmi2Discard;
}

constexpr int noAnswerableKind = -1;

// A fmi2Get*Status call: `answer` gives the value for the one kind this FMU can answer.
template <class T, class Answer>
fmi2Status statusQuery(fmi2Component c, const char* function, fmi2StatusKind asked, int answerable, T* value,
                       Answer&& answer) {
    return guarded(c, function, allowed::getStatus, [&](Component& u) {
        requireOut(value, "value");
        if (static_cast<int>(asked) != answerable) return noSuchStatus(u, function, asked);
        *value = answer(u);
        return fmi2OK;
    });
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
    return guarded(c, "fmi2SetDebugLogging", allowed::setDebugLogging,
                   [&](Component& u) { u.setDebugLogging(loggingOn != fmi2False, nCategories, categories); });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible*/, fmi2Boolean loggingOn) {
    if (functions == nullptr) return nullptr;
    const auto fail = [&](const std::string& why) -> fmi2Component {
        fmi2LogSink(*functions, instanceName != nullptr ? instanceName : "")
            ->send(Status::error, categoryForStatus(Status::error), "fmi2Instantiate: " + why);
        return nullptr;
    };
    try {
        if (instanceName == nullptr || instanceName[0] == '\0') return fail("instanceName is empty");
        if (fmuType != fmi2CoSimulation)
            return fail("fmuType " + std::to_string(fmuType) + " requested; this FMU implements Co-Simulation only");
        const UnitInfo info = avcosimUnitInfo();
        if (fmuGUID == nullptr || info.guid != fmuGUID)
            return fail(std::string("GUID '") + (fmuGUID != nullptr ? fmuGUID : "(null)") + "' does not match '" +
                        info.guid + "' of " + info.modelIdentifier);
        if (fmuResourceLocation == nullptr) return fail("fmuResourceLocation is null");
        std::string resources = pathFromFileUri(fmuResourceLocation);
        return new Component(FmiVersion::fmi2, instanceName, std::move(resources),
                             fmi2LogSink(*functions, instanceName), loggingOn != fmi2False);
    } catch (const std::exception& e) {
        return fail(e.what());
    } catch (...) {
        return fail("unknown exception while creating the unit");
    }
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Component*>(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    return guarded(c, "fmi2SetupExperiment", allowed::setupExperiment, [&](Component& u) {
        u.setupExperiment(toleranceDefined != fmi2False, tolerance, startTime, stopTimeDefined != fmi2False, stopTime);
    });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2EnterInitializationMode", allowed::enterInitializationMode,
                   [](Component& u) { u.enterInitializationMode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2ExitInitializationMode", allowed::exitInitializationMode,
                   [](Component& u) { u.exitInitializationMode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
    return guarded(c, "fmi2Terminate", allowed::terminate, [](Component& u) { u.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
    return guarded(c, "fmi2Reset", allowed::reset, [](Component& u) { u.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    return guarded(c, "fmi2GetReal", allowed::getValues, [&](Component& u) { u.getReal(vr, nvr, value); });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    return guarded(c, "fmi2GetInteger", allowed::getValues, [&](Component& u) { u.getInteger(vr, nvr, value); });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    return guarded(c, "fmi2GetBoolean", allowed::getValues, [&](Component& u) { u.getBoolean(vr, nvr, value); });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    return guarded(c, "fmi2GetString", allowed::getValues, [&](Component& u) { u.getString(vr, nvr, value); });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    return guarded(c, "fmi2SetReal", allowed::setValues, [&](Component& u) { u.setReal(vr, nvr, value); });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return guarded(c, "fmi2SetInteger", allowed::setValues, [&](Component& u) { u.setInteger(vr, nvr, value); });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    return guarded(c, "fmi2SetBoolean", allowed::setValues, [&](Component& u) { u.setBoolean(vr, nvr, value); });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    return guarded(c, "fmi2SetString", allowed::setValues, [&](Component& u) { u.setString(vr, nvr, value); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
    return guarded(c, "fmi2GetFMUstate", allowed::fmuState, [&](Component& u) { u.getFmuState(state); });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    return guarded(c, "fmi2SetFMUstate", allowed::fmuState, [&](Component& u) { u.setFmuState(state); });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
    return guarded(c, "fmi2FreeFMUstate", allowed::fmuState, [&](Component& u) { u.freeFmuState(state); });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
    return guarded(c, "fmi2SerializedFMUstateSize", allowed::fmuState, [&](Component& u) {
        requireOut(size, "size");
        *size = u.serializedFmuStateSize(state);
    });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[], size_t size) {
    return guarded(c, "fmi2SerializeFMUstate", allowed::fmuState,
                   [&](Component& u) { u.serializeFmuState(state, serializedState, size); });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate* state) {
    return guarded(c, "fmi2DeSerializeFMUstate", allowed::fmuState, [&](Component& u) {
        requireOut(state, "FMUstate");
        *state = u.deserializeFmuState(serializedState, size);
    });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[],
                                        size_t, const fmi2Real[], fmi2Real[]) {
    return guarded(c, "fmi2GetDirectionalDerivative", allowed::directionalDerivative,
                   [](Component&) { unsupported("providesDirectionalDerivative=\"false\""); });
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
    return guarded(c, "fmi2SetRealInputDerivatives", allowed::setRealInputDerivatives,
                   [](Component&) { unsupported("canInterpolateInputs=\"false\""); });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
    return guarded(c, "fmi2GetRealOutputDerivatives", allowed::getRealOutputDerivatives,
                   [](Component&) { unsupported("maxOutputDerivativeOrder=\"0\""); });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint*/) {
    return guarded(c, "fmi2DoStep", allowed::doStep,
                   [&](Component& u) { return u.doStep(currentCommunicationPoint, communicationStepSize); });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    // Steps are synchronous, so the only state that allows this call is never entered.
    return guarded(c, "fmi2CancelStep", allowed::cancelStep, [](Component&) {});
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
    return statusQuery(c, "fmi2GetStatus", s, noAnswerableKind, value, [](Component&) { return fmi2OK; });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    return statusQuery(c, "fmi2GetRealStatus", s, fmi2LastSuccessfulTime, value,
                       [](Component& u) { return u.lastSuccessfulTime(); });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
    return statusQuery(c, "fmi2GetIntegerStatus", s, noAnswerableKind, value, [](Component&) { return 0; });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    // A discarded step asks for a shorter one, never for the end of the simulation.
    return statusQuery(c, "fmi2GetBooleanStatus", s, fmi2Terminated, value, [](Component&) { return fmi2False; });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
    return statusQuery(c, "fmi2GetStringStatus", s, noAnswerableKind, value, [](Component&) { return ""; });
}

}  // extern "C"
