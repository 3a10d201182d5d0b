// Pieces of the SSP systems the studies run: the disturbance unit, and for the studies on the
// adaptive-study plant (identification, adaptive control, the final comparison) that plant unit
// and its disturbance's colouring.
#pragma once

#include "master/studies/common/unit_settings.hpp"
#include "master/system/system_description.hpp"

#include <cstdint>
#include <string>

namespace avcosim::master {

// Accelerometer noise of the adaptive-study plant (std, m/s^2), as the study's sigman.
inline constexpr double kSensorNoiseStd = 1e-3;

// The colouring of the disturbance force (Annex B2: Wdist = 8/(s + 10), rad/s).
inline constexpr double kWdistGain = 8.0, kWdistPole = 10.0;

// The settings of the adaptive-study plant unit: structure adaptive_study (exact ZOH integration,
// the plant being linear), accelerometer noise kSensorNoiseStd from noiseSeed.
ThreeCartPlantSettings adaptivePlantSettings(std::int64_t noiseSeed);

// The ThreeCartPlant unit named "plant" with these settings; connectors u, d, am1, am2.
SsdComponent plantUnit(const ThreeCartPlantSettings& settings);

// plantUnit(adaptivePlantSettings(noiseSeed)).
SsdComponent adaptivePlant(std::int64_t noiseSeed);

// The DisturbanceSource unit named "disturbance"; connector d.
SsdComponent disturbanceUnit(const DisturbanceSourceSettings& settings);

}  // namespace avcosim::master
