// The loop the robust-plant studies run as SSP systems: disturbance -> plant, plant am2 and am3
// -> controller y1 and y2, controller u1 -> plant u.
#pragma once

#include "master/system/system_description.hpp"

#include <vector>

namespace avcosim::master {

// Connections of components named "disturbance", "plant" and "controller".
std::vector<SsdConnection> plantControllerConnections();

// A controller unit's enable time that keeps it off for a whole run ending at stopTime.
double disabledEnableTime(double stopTime);

}  // namespace avcosim::master
