// The loop Annex A simulates and plots: coloured disturbance dist -> Wdist -> carts (study model,
// or the accelerations with their force terms) with the nominal actuator, closed by a controller or
// left open; outputs xm2, am2, am3, fs.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"
#include "core/robust_problem/cart_model.hpp"

#include <optional>

namespace avcosim::robust_problem {

// controller: am2, am3 -> u (namedForThePlant); none: the open loop (u = 0).
lti::StateSpace disturbanceLoop(const plant::Structure& structure, const std::optional<lti::StateSpace>& controller,
                                AccelerationModel accelerations = AccelerationModel::Study);

// The same loop on the plant unit's linear model (plant::plantModel): its accelerations carry the
// direct force terms the design model leaves out, so the actuator force reaches am3. Inputs: the
// disturbance force d; outputs x2, am2, am3, fs.
lti::StateSpace physicalDisturbanceLoop(const plant::Structure& structure, const lti::StateSpace& controller);

}  // namespace avcosim::robust_problem
