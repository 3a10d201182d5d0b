// Advances the plant's state over one communication step with the inputs held constant.
#pragma once

#include <span>

namespace avcosim::plant {

class PlantStepper {
public:
    virtual ~PlantStepper() = default;
    // state (x1..x3, v1..v3, fa) from t to t + h under command u and disturbance force d.
    // Never allocates; throws std::runtime_error (naming the cause) when it cannot.
    virtual void step(double t, double h, double u, double d, std::span<double> state) = 0;
};

}  // namespace avcosim::plant
