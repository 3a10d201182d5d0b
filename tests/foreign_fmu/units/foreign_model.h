/* Test FMUs written the way a small hand-made exporter writes them, straight from the FMI 2.0
 * standard and without the project's export layer: one C file of fmi2* functions
 * (foreign_fmi2.c) over a model file that defines `foreignModel`. Variables live in arrays
 * indexed by value reference; Real and Integer references are numbered separately (the standard
 * only asks for uniqueness per type), Enumerations go with the Integers. */
#ifndef FOREIGN_MODEL_H
#define FOREIGN_MODEL_H

#include <stddef.h>

#include "fmi/fmi2_abi.h"

#define FOREIGN_MAX_VARIABLES 16

typedef struct {
    double time;
    double startTime;
    double real[FOREIGN_MAX_VARIABLES];
    int integer[FOREIGN_MAX_VARIABLES];
} ModelData;

typedef struct {
    const char* guid;
    unsigned nReals, nIntegers;
    /* Model Exchange view: the continuous states and their derivatives, as Real references. */
    unsigned nStates;
    const unsigned* stateReferences;
    const unsigned* derivativeReferences;
    void (*setStartValues)(ModelData* m);
    /* Outputs, derivatives and locals from time, states, inputs and parameters. */
    void (*calculateValues)(ModelData* m);
    /* Co-Simulation: advance the states from m->time by h. Returns fmi2OK (the caller then
     * advances time by h), or the status of a step that did not complete with *why saying what
     * happened: fmi2Discard (m->time holds the time the step reached), fmi2Error or fmi2Fatal. */
    fmi2Status (*doStep)(ModelData* m, double h, const char** why);
} ForeignModel;

extern const ForeignModel foreignModel;

#endif
