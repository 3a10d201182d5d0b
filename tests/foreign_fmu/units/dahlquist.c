/* Dahlquist's test equation with an input: der(x) = -k*x + u, x(0) = 1. Co-Simulation steps
 * integrate it with solver.substeps classic Runge-Kutta steps per communication step. */
#include "tests/foreign_fmu/units/foreign_model.h"

enum { vrTime, vrX, vrDerX, vrK, vrU };  /* Real */
enum { vrSubsteps };                       /* Integer */

static const unsigned states[] = {vrX};
static const unsigned derivatives[] = {vrDerX};

static void setStartValues(ModelData* m) {
    m->real[vrX] = 1.0;
    m->real[vrK] = 1.0;
    m->real[vrU] = 0.0;
    m->integer[vrSubsteps] = 10;
}

static double slope(const ModelData* m, double x) { return -m->real[vrK] * x + m->real[vrU]; }

static void calculateValues(ModelData* m) { m->real[vrDerX] = slope(m, m->real[vrX]); }

static fmi2Status doStep(ModelData* m, double h, const char** why) {
    if (m->integer[vrSubsteps] < 1) {
        *why = "solver.substeps must be at least 1";
        return fmi2Error;
    }
    const double dt = h / m->integer[vrSubsteps];
    double x = m->real[vrX];
    for (int i = 0; i < m->integer[vrSubsteps]; ++i) {
        const double k1 = slope(m, x);
        const double k2 = slope(m, x + 0.5 * dt * k1);
        const double k3 = slope(m, x + 0.5 * dt * k2);
        const double k4 = slope(m, x + dt * k3);
        x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    m->real[vrX] = x;
    return fmi2OK;
}

const ForeignModel foreignModel = {
    "{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0001}", 5, 1, 1, states, derivatives,
    setStartValues, calculateValues, doStep};
