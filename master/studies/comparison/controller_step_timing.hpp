// Compute cost of a controller per sample, measured apart from the rest of the loop by replaying
// the measurements a co-simulated run fed it:
//  - through its FMU: a fresh instance of the controller unit, set the run's inputs, fmi2DoStep
//    timed call by call (the clock read itself is measured too and reported beside it);
//  - its core algorithm alone: the same arithmetic without FMI (core/lti's held-input stepper for
//    the LTI controller, core/adaptive's RLS feedforward filter for the adaptive one).
// Both replays must reproduce the run's command (a controller is deterministic given its inputs);
// the largest deviation is returned so that a replay that timed something else shows.
#pragma once

#include "core/lti/state_space.hpp"
#include "master/studies/common/control_cases.hpp"
#include "master/studies/comparison/compared_controllers.hpp"
#include "master/studies/comparison/comparison_run.hpp"

namespace avcosim::master::comparison {

struct StepTiming {
    double secondsPerSample = 0.0;  // mean over the replayed samples
    double maxDeviation = 0.0;      // max |u replayed - u recorded| over the record
    std::size_t samples = 0;
};

// Through the FMU: in step n the controller receives the measurements of t_n+1 and its output
// after the step is compared with the recorded u(t_n+1) (Gauss-Seidel, plant first).
StepTiming timeControllerFmu(const ComparedController& controller, const RunRecord& run, double h);

// The LTI controller (continuous, inputs am1, am2) discretised exactly over h, stepped as
// LtiController does.
StepTiming timeLtiCore(const lti::StateSpace& controller, const RunRecord& run, double h);

// The RLS case's filter, stepped with (am1, am2) as the unit steps it.
StepTiming timeAdaptiveCore(const ControlCase& rls, const PathEstimates& paths,
                            const RunRecord& run);

// Mean cost of one steady_clock read pair (what each timed call carries on top of its own cost).
double clockReadSeconds();

}  // namespace avcosim::master::comparison
