// A plant of the uncertainty set as ThreeCartPlant parameters, and how the analysed worst case
// is turned into one.
//
// The unit has springs, dampers, an actuator gain/(s + pole) and an input delay, so the dynamic
// perturbations can only be matched through those: the product of the two input multipliers of
// the worst case at its frequency w*, m = (1 + Wunmod deltaT)(1 + Wunc unc), is realised exactly
// at w* by e^(-j w* tau) g (jw* + 50) / (50 (jw* + p)), with the largest delay tau <= 0.05 s for
// which a positive gain g and pole p exist; away from w* the realised multiplier differs.
#pragma once

#include "core/robust/worst_case.hpp"

#include <complex>
#include <string>
#include <vector>

namespace avcosim::master {

struct PlantRealisation {
    std::vector<double> stiffness, damping;  // per spring (empty: the structure's values)
    double actuatorGain = 50.0, actuatorPole = 50.0, inputDelay = 0.0;
};

struct WorstCaseRealisation {
    PlantRealisation plant;
    double frequency = 0.0;                  // w* (rad/s)
    std::complex<double> analysedMultiplier;  // m at w*
    std::complex<double> realisedMultiplier;  // the unit's at w*
    // Largest |realised - analysed| / |analysed| of the multiplier over w* / 3 .. 3 w*.
    double bandMismatch = 0.0;
    std::string note;                        // what was realised, in words
};

// worstCase: of the closed loop of the tied (k, b) plant; spring count of the structure.
WorstCaseRealisation realiseWorstCase(const robust::WorstCase& worstCase, std::size_t springs);

}  // namespace avcosim::master
