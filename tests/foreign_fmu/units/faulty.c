/* A unit that misbehaves on purpose, for the master's fault tests: from the first step that
 * starts at or after faultTime it does what `fault` says: nothing (none), stops half way through
 * the step (discard: fmi2Discard, its last successful time in the middle of the step), fails
 * (error: fmi2Error; fatal: fmi2Fatal), crashes (crash: a store to an unmapped address, as a wild
 * pointer makes) or never returns (hang). Its output y is the time it has reached. */
#include <stdint.h>
#include <unistd.h>

#include "tests/foreign_fmu/units/foreign_model.h"

enum { vrTime, vrFaultTime, vrY };  /* Real */
enum { vrFault };                   /* Integer (Enumeration FaultKind) */
enum { none = 1, discard, error, fatal, crash, hang };

static void setStartValues(ModelData* m) {
    m->real[vrFaultTime] = 0.5;
    m->integer[vrFault] = none;
}

static void calculateValues(ModelData* m) { m->real[vrY] = m->time; }

static fmi2Status doStep(ModelData* m, double h, const char** why) {
    const double faultTime = m->real[vrFaultTime];
    if (m->time < faultTime - 1e-9 * (1.0 + (faultTime < 0 ? -faultTime : faultTime))) return fmi2OK;
    switch (m->integer[vrFault]) {
    case discard:
        m->time += 0.5 * h;
        *why = "stopped half way through the step (fault = discard)";
        return fmi2Discard;
    case error:
        *why = "failed on purpose (fault = error)";
        return fmi2Error;
    case fatal:
        *why = "failed on purpose, beyond repair (fault = fatal)";
        return fmi2Fatal;
    case crash: {
        int* volatile wild = (int*)(uintptr_t)16; /* volatile: the compiler cannot see where it points */
        *wild = 1;
        break;
    }
    case hang:
        for (;;) sleep(1);
    }
    return fmi2OK;
}

const ForeignModel foreignModel = {
    "{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0003}", 3, 1, 0, NULL, NULL,
    setStartValues, calculateValues, doStep};
