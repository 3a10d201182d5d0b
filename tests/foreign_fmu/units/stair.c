/* A stair: the Integer `counter` moves by one (up or down, an Enumeration parameter) at every
 * multiple of `period` after the start time; `level[1]` = height * counter + offset.u passes its
 * input straight through (direct feedthrough). */
#include <math.h>

#include "tests/foreign_fmu/units/foreign_model.h"

enum { vrTime, vrPeriod, vrOffsetU, vrLevel1, vrHeight, vrNextTick };  /* Real */
enum { vrCounter, vrDirection };                                      /* Integer, Enumeration */
enum { directionUp = 1, directionDown = 2 };

static void setStartValues(ModelData* m) {
    m->real[vrPeriod] = 0.5;
    m->real[vrOffsetU] = 0.0;
    m->real[vrHeight] = 0.25;
    m->integer[vrDirection] = directionUp;
}

static void calculateValues(ModelData* m) {
    /* A tick that the grid t0 + n*h should hit exactly may land a rounding error early. */
    const double ticks = floor((m->time - m->startTime) / m->real[vrPeriod] + 1e-9);
    m->integer[vrCounter] = (m->integer[vrDirection] == directionDown ? -1 : 1) * (int)ticks;
    m->real[vrNextTick] = m->startTime + (ticks + 1.0) * m->real[vrPeriod];
    m->real[vrLevel1] = m->real[vrHeight] * m->integer[vrCounter] + m->real[vrOffsetU];
}

static fmi2Status doStep(ModelData* m, double h, const char** why) {
    (void)h;
    if (!(m->real[vrPeriod] > 0.0)) {
        *why = "period must be > 0";
        return fmi2Error;
    }
    if (m->integer[vrDirection] != directionUp && m->integer[vrDirection] != directionDown) {
        *why = "direction must be up (1) or down (2)";
        return fmi2Error;
    }
    return fmi2OK;
}

const ForeignModel foreignModel = {
    "{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0002}", 6, 2, 0, NULL, NULL,
    setStartValues, calculateValues, doStep};
