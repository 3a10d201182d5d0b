// Pieces of the SSP systems the two adaptive studies run: the adaptive-study plant unit.
#pragma once

#include "system/system_description.hpp"

#include <cstdint>
#include <string>

namespace avcosim::master::adaptive_study {

// Accelerometer noise of the adaptive-study plant (std, m/s^2), as the study's sigman.
inline constexpr double kSensorNoiseStd = 1e-3;

// The ThreeCartPlant unit named "plant", structure adaptive_study (exact ZOH integration, the
// plant being linear), accelerometer noise kSensorNoiseStd from noiseSeed; connectors u, d, am1, am2.
SsdComponent adaptivePlant(std::int64_t noiseSeed);

}  // namespace avcosim::master::adaptive_study
