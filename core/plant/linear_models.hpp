// The structure's linear state-space models, as the study writes them (Annex A).
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"

namespace avcosim::plant {

// The carts alone: states x1..xn, v1..vn; inputs fs (actuator force on the actuator's cart) and
// ds (disturbance force on the disturbance cart); outputs x1..xn, v1..vn, a1..an, where the
// accelerations carry the direct force terms (D = [0; B2]). A = [0 I; -M^-1 K  -M^-1 B] exactly as
// Annex A assembles it. For a nonlinear structure this is the linearisation at rest (cubic terms
// have no slope there; saturation is not reached).
lti::StateSpace mechanicalModel(const Structure& structure);

// mechanicalModel with the actuator gain/(s + pole) in front of fs: states x1..xn, v1..vn, fa;
// inputs u (actuator command), d (disturbance force); outputs x1..xn, v1..vn, a1..an, fs.
lti::StateSpace plantModel(const Structure& structure);

}  // namespace avcosim::plant
