// The study's nominal H-infinity design: optimal gamma on the generalized plant, checked
// independently (core/robust's verified bisection), and the controller named as the plant's
// signals so that it reads am2, am3 and drives u.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/robust/hinf_synthesis.hpp"

namespace avcosim::robust_problem {

struct HinfDesign {
    robust::HinfResult synthesis;
    lti::StateSpace controller;  // am2, am3 -> u
    double seconds = 0.0;        // wall-clock time of the synthesis
};

// P: a generalized plant of generalizedPlant() (measurements m1, m2; control u).
HinfDesign designHinf(const lti::StateSpace& P, const robust::HinfOptions& options = {});

// K (m1, m2 -> u) renamed for the plant it runs on: am2, am3 -> u.
lti::StateSpace namedForThePlant(lti::StateSpace K);

}  // namespace avcosim::robust_problem
