// The study's design model of the carts (Annex A's Planta): the mechanical model of the structure
// with the accelerations computed from the states only. Annex A writes C = [0 1 0 0 0 0; A(5,:);
// A(6,:)] and D = 0, i.e. it leaves out the direct terms of the forces on the accelerations that
// plant::mechanicalModel (and the plant unit) keep; the design follows the study, the plant unit is
// the physical model, so a co-simulation also exercises that model error.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"

namespace avcosim::robust_problem {

enum class AccelerationModel {
    Study,              // Annex A: accelerations from the states only
    WithForceTerms,     // as the plant unit measures them: the forces on a cart reach its accelerometer
};

// Inputs fs (force on the actuator's cart), ds (force on the disturbance cart); outputs xm2
// (displacement of the cart of accelerometer am2), am2, am3 (accelerations of the carts of those
// accelerometers, with or without the direct force terms). Throws std::invalid_argument when the
// structure has no accelerometer am2 or am3.
lti::StateSpace studyCartModel(const plant::Structure& structure, AccelerationModel accelerations = AccelerationModel::Study);

}  // namespace avcosim::robust_problem
