#include "master/studies/common/plant_controller_loop.hpp"

namespace avcosim::master {

std::vector<SsdConnection> plantControllerConnections() {
    return {{"disturbance", "d", "plant", "d"},
            {"plant", "am2", "controller", "y1"},
            {"plant", "am3", "controller", "y2"},
            {"controller", "u1", "plant", "u"}};
}

double disabledEnableTime(double stopTime) { return 2.0 * stopTime + 1.0; }

}  // namespace avcosim::master
