// The plant (robust_study structure, exact map) under the DisturbanceSource's coloured-noise
// force, as a system held in memory: two packed units that allocate nothing while they step.
#pragma once

#include "master/system/system_description.hpp"

namespace avcosim::master::testing {

// Units from AVCOSIM_TEST_FMU_DIR; DefaultExperiment from 0 to stopTime.
SystemDescription drivenPlant(double stopTime);

}  // namespace avcosim::master::testing
