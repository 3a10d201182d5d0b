#include "core/lti/held_pulse_response.hpp"

#include <stdexcept>

namespace avcosim::lti {

std::vector<double> heldPulseResponse(const StateSpace& continuous, double h, std::size_t taps) {
    continuous.validate();
    if (continuous.isDiscrete() || continuous.inputCount() != 1 || continuous.outputCount() != 1)
        throw std::invalid_argument("heldPulseResponse needs a continuous single-input single-output system");
    const StateSpace sampled = discretizeZoh(continuous, h);
    std::vector<double> r(taps, 0.0);
    Eigen::VectorXd x = sampled.B.col(0);
    for (std::size_t k = 1; k < taps; ++k) {
        r[k] = (sampled.C * x)(0);
        x = sampled.A * x;
    }
    if (taps > 1) r[1] += sampled.D(0, 0);
    return r;
}

}  // namespace avcosim::lti
