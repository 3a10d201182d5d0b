/* The fmi2* functions of the foreign test FMUs, written from the FMI 2.0 standard's text
 * (chapters 2-4): Co-Simulation in full, the Model Exchange functions a continuous model needs,
 * and fmi2Error with a log message for the optional features (FMU state, serialisation,
 * directional derivatives, input/output derivatives, asynchronous steps). Memory comes from the
 * importer's allocateMemory/freeMemory callbacks, as the standard intends when
 * canNotUseMemoryManagementFunctions is not declared. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define AVCOSIM_FMI2_EXPORT
#include "fmi/fmi2_abi.h"

#include "tests/foreign_fmu/units/foreign_model.h"

#define EXPORT __attribute__((visibility("default")))

typedef enum { instantiated, initializationMode, stepping, terminated, failed } Phase;

typedef struct {
    fmi2CallbackFunctions callbacks;
    char* name;
    Phase phase;
    fmi2Type type;
    ModelData data;
} Instance;

static void logMessage(const Instance* c, fmi2Status status, const char* category, const char* format, ...) {
    char text[512];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    /* Passed as an argument, never as the format: the importer formats what it receives. */
    c->callbacks.logger(c->callbacks.componentEnvironment, c->name, status, category, "%s", text);
}

static fmi2Status fail(Instance* c, const char* function, const char* why) {
    logMessage(c, fmi2Error, "logStatusError", "%s: %s", function, why);
    return fmi2Error;
}

/* After fmi2Fatal the standard allows no further call to any instance of the FMU: one that is made
 * anyway ends the process, so that a master making it cannot go unnoticed. */
static int fatalReturned = 0;

static void refuseAfterFatal(const char* function) {
    if (!fatalReturned) return;
    fprintf(stderr, "%s called after fmi2Fatal, which FMI 2.0 forbids\n", function);
    abort();
}

static fmi2Status unsupported(fmi2Component c, const char* function) {
    return fail((Instance*)c, function, "not supported by this FMU");
}

EXPORT const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
EXPORT const char* fmi2GetVersion(void) { return fmi2Version; }

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                                     fmi2String resourceLocation, const fmi2CallbackFunctions* functions,
                                     fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)resourceLocation;
    (void)visible;
    (void)loggingOn;
    if (functions == NULL || functions->logger == NULL) return NULL;
    Instance probe = {*functions, (char*)(instanceName != NULL ? instanceName : "?"), instantiated, fmuType, {0}};
    if (functions->allocateMemory == NULL || functions->freeMemory == NULL) {
        fail(&probe, "fmi2Instantiate", "the allocateMemory and freeMemory callbacks are required");
        return NULL;
    }
    if (instanceName == NULL || instanceName[0] == '\0') {
        fail(&probe, "fmi2Instantiate", "instanceName is empty");
        return NULL;
    }
    if (guid == NULL || strcmp(guid, foreignModel.guid) != 0) {
        fail(&probe, "fmi2Instantiate", "the GUID does not match the model description");
        return NULL;
    }
    if (fmuType == fmi2ModelExchange && foreignModel.nStates == 0) {
        fail(&probe, "fmi2Instantiate", "this FMU offers Co-Simulation only");
        return NULL;
    }
    Instance* c = functions->allocateMemory(1, sizeof(Instance));
    if (c == NULL) return NULL;
    c->name = functions->allocateMemory(strlen(instanceName) + 1, 1);
    if (c->name == NULL) {
        functions->freeMemory(c);
        return NULL;
    }
    strcpy(c->name, instanceName);
    c->callbacks = *functions;
    c->phase = instantiated;
    c->type = fmuType;
    foreignModel.setStartValues(&c->data);
    return c;
}

EXPORT void fmi2FreeInstance(fmi2Component component) {
    refuseAfterFatal("fmi2FreeInstance");
    Instance* c = component;
    if (c == NULL) return;
    fmi2CallbackFreeMemory freeMemory = c->callbacks.freeMemory;
    freeMemory(c->name);
    freeMemory(c);
}

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t n, const fmi2String categories[]) {
    (void)c;
    (void)loggingOn;
    (void)n;
    (void)categories;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component component, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                      fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance* c = component;
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (c->phase != instantiated) return fail(c, "fmi2SetupExperiment", "only allowed after fmi2Instantiate");
    c->data.time = c->data.startTime = startTime;
    return fmi2OK;
}

/* A change of phase allowed only from `from`; the values are recomputed on entering `to`. */
static fmi2Status changePhase(fmi2Component component, const char* function, Phase from, Phase to, const char* why) {
    Instance* c = component;
    if (c->phase != from) return fail(c, function, why);
    c->phase = to;
    if (to != terminated) foreignModel.calculateValues(&c->data);
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    return changePhase(c, "fmi2EnterInitializationMode", instantiated, initializationMode,
                       "only allowed after fmi2SetupExperiment");
}
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return changePhase(c, "fmi2ExitInitializationMode", initializationMode, stepping, "not in initialization mode");
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    refuseAfterFatal("fmi2Terminate");
    return changePhase(c, "fmi2Terminate", stepping, terminated, "the FMU is not initialized");
}

EXPORT fmi2Status fmi2Reset(fmi2Component component) {
    refuseAfterFatal("fmi2Reset");
    Instance* c = component;
    memset(&c->data, 0, sizeof c->data);
    foreignModel.setStartValues(&c->data);
    c->phase = instantiated;
    return fmi2OK;
}

/* Value access. */

static fmi2Status checkReferences(Instance* c, const char* function, const fmi2ValueReference vr[], size_t n,
                                  unsigned count) {
    if (n > 0 && vr == NULL) return fail(c, function, "vr is NULL");
    for (size_t i = 0; i < n; ++i)
        if (vr[i] >= count) {
            logMessage(c, fmi2Error, "logStatusError", "%s: unknown value reference %u", function, vr[i]);
            return fmi2Error;
        }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component component, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    refuseAfterFatal("fmi2GetReal");
    Instance* c = component;
    if (c->phase == instantiated) return fail(c, "fmi2GetReal", "not allowed before initialization");
    if (checkReferences(c, "fmi2GetReal", vr, n, foreignModel.nReals) != fmi2OK) return fmi2Error;
    c->data.real[0] = c->data.time; /* value reference 0 is the independent variable */
    for (size_t i = 0; i < n; ++i) value[i] = c->data.real[vr[i]];
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component component, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
    Instance* c = component;
    if (c->phase == instantiated) return fail(c, "fmi2GetInteger", "not allowed before initialization");
    if (checkReferences(c, "fmi2GetInteger", vr, n, foreignModel.nIntegers) != fmi2OK) return fmi2Error;
    for (size_t i = 0; i < n; ++i) value[i] = c->data.integer[vr[i]];
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
    (void)value;
    return checkReferences(c, "fmi2GetBoolean", vr, n, 0);
}

EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    (void)value;
    return checkReferences(c, "fmi2GetString", vr, n, 0);
}

EXPORT fmi2Status fmi2SetReal(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    refuseAfterFatal("fmi2SetReal");
    Instance* c = component;
    if (checkReferences(c, "fmi2SetReal", vr, n, foreignModel.nReals) != fmi2OK) return fmi2Error;
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] == 0) return fail(c, "fmi2SetReal", "time cannot be set");
        c->data.real[vr[i]] = value[i];
    }
    if (c->phase != instantiated) foreignModel.calculateValues(&c->data);
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component component, const fmi2ValueReference vr[], size_t n,
                                 const fmi2Integer value[]) {
    Instance* c = component;
    if (checkReferences(c, "fmi2SetInteger", vr, n, foreignModel.nIntegers) != fmi2OK) return fmi2Error;
    for (size_t i = 0; i < n; ++i) c->data.integer[vr[i]] = value[i];
    if (c->phase != instantiated) foreignModel.calculateValues(&c->data);
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
    (void)value;
    return checkReferences(c, "fmi2SetBoolean", vr, n, 0);
}

EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    (void)value;
    return checkReferences(c, "fmi2SetString", vr, n, 0);
}

/* Optional features this FMU declares it does not have. */

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
    (void)s;
    return unsupported(c, "fmi2GetFMUstate");
}
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    (void)s;
    return unsupported(c, "fmi2SetFMUstate");
}
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
    (void)s;
    return unsupported(c, "fmi2FreeFMUstate");
}
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
    (void)s;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size) {
    (void)s;
    (void)bytes;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate");
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* s) {
    (void)bytes;
    (void)size;
    (void)s;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference z[], size_t nz,
                                               const fmi2ValueReference v[], size_t nv, const fmi2Real dv[],
                                               fmi2Real dz[]) {
    (void)z, (void)nz, (void)v, (void)nv, (void)dv, (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr, (void)n, (void)order, (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer order[], fmi2Real value[]) {
    (void)vr, (void)n, (void)order, (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

/* Co-Simulation. */

EXPORT fmi2Status fmi2DoStep(fmi2Component component, fmi2Real currentCommunicationPoint,
                             fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    refuseAfterFatal("fmi2DoStep");
    Instance* c = component;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (c->phase != stepping || c->type != fmi2CoSimulation) return fail(c, "fmi2DoStep", "not in step mode");
    if (!(communicationStepSize > 0.0)) return fail(c, "fmi2DoStep", "the step size must be > 0");
    if (currentCommunicationPoint - c->data.time > 1e-9 * (1.0 + c->data.time) ||
        c->data.time - currentCommunicationPoint > 1e-9 * (1.0 + c->data.time))
        return fail(c, "fmi2DoStep", "currentCommunicationPoint is not the time reached by the last step");
    const char* why = "";
    const fmi2Status status = foreignModel.doStep(&c->data, communicationStepSize, &why);
    if (status == fmi2OK) c->data.time = currentCommunicationPoint + communicationStepSize;
    if (status == fmi2OK || status == fmi2Discard) {
        foreignModel.calculateValues(&c->data);
        if (status == fmi2OK) return fmi2OK;
    }
    if (status == fmi2Error) c->phase = failed;
    if (status == fmi2Fatal) fatalReturned = 1;
    logMessage(c, status, status == fmi2Discard ? "logStatusDiscard" : "logStatusError", "fmi2DoStep: %s", why);
    return status;
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStatus");
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component component, const fmi2StatusKind s, fmi2Real* value) {
    Instance* c = component;
    if (s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus");
    *value = c->data.time;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetIntegerStatus");
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetBooleanStatus");
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStringStatus");
}

/* Model Exchange (FMI 2.0 chapter 3), for models with continuous states and no events. */

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) {
    (void)c;
    return fmi2OK;
}
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
    (void)c;
    memset(info, 0, sizeof *info);
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    (void)c;
    return fmi2OK;
}
EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                              fmi2Boolean* enterEventMode, fmi2Boolean* terminateSimulation) {
    (void)c;
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetTime(fmi2Component component, fmi2Real time) {
    Instance* c = component;
    c->data.time = time;
    foreignModel.calculateValues(&c->data);
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component component, const fmi2Real x[], size_t nx) {
    Instance* c = component;
    if (nx != foreignModel.nStates) return fail(c, "fmi2SetContinuousStates", "wrong number of states");
    for (size_t i = 0; i < nx; ++i) c->data.real[foreignModel.stateReferences[i]] = x[i];
    foreignModel.calculateValues(&c->data);
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component component, fmi2Real x[], size_t nx) {
    Instance* c = component;
    if (nx != foreignModel.nStates) return fail(c, "fmi2GetContinuousStates", "wrong number of states");
    for (size_t i = 0; i < nx; ++i) x[i] = c->data.real[foreignModel.stateReferences[i]];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component component, fmi2Real dx[], size_t nx) {
    Instance* c = component;
    if (nx != foreignModel.nStates) return fail(c, "fmi2GetDerivatives", "wrong number of states");
    for (size_t i = 0; i < nx; ++i) dx[i] = c->data.real[foreignModel.derivativeReferences[i]];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component component, fmi2Real indicators[], size_t ni) {
    (void)indicators;
    return ni == 0 ? fmi2OK : fail(component, "fmi2GetEventIndicators", "this model has no event indicators");
}
EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component component, fmi2Real nominals[], size_t nx) {
    Instance* c = component;
    if (nx != foreignModel.nStates) return fail(c, "fmi2GetNominalsOfContinuousStates", "wrong number of states");
    for (size_t i = 0; i < nx; ++i) nominals[i] = 1.0;
    return fmi2OK;
}
