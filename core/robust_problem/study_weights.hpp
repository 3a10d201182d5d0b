// The blocks of the robust study's design problem (thesis ch. 4, Annex A), each with the signal
// names Annex A gives it, so that the generalized plant is assembled by name like the MATLAB program.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust_problem {

// Bounds of the normalised dynamic uncertainties.
inline constexpr double kDelayUncertaintyBound = 0.4;     // |deltaT|: covers an input delay up to 0.05 s
inline constexpr double kActuatorUncertaintyBound = 0.35; // |unc|
// Sensor noise scaling on the two accelerometer measurements.
inline constexpr double kNoiseGainAm2 = 0.001;
inline constexpr double kNoiseGainAm3 = 0.05;

// ActNom = 1 / (s/50 + 1): u -> fs.
lti::StateSpace nominalActuator(const char* input = "u", const char* output = "fs");
// Wunmod = 2.1 s / (s + 40): bound of the multiplicative error of a delay up to 0.05 s.
lti::StateSpace unmodelledDynamicsWeight(const char* input, const char* output);
// Wunc = makeweight(0.4, 2, 1.5): relative actuator uncertainty, 0.4 at DC, 1 at 2 rad/s, 1.5 at HF.
lti::StateSpace actuatorUncertaintyWeight(const char* input, const char* output);
// Wu = 15 (s + 50) / (s + 500): u -> e1.
lti::StateSpace controlWeight();
// WP = (1/0.28) (s + 0.15) / (s + 16): am2 -> e2.
lti::StateSpace performanceWeight();
// Wacc3 = (1/70) (s + 20) / (s + 0.15): am3 -> e3.
lti::StateSpace accelerationWeight();
// Wdist = 0.25 / (s + 0.25): dist -> ds (colouring of the disturbance force).
lti::StateSpace disturbanceColouring();

}  // namespace avcosim::robust_problem
