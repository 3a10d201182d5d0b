// The K-step of D-G-K iteration as an H-infinity problem. On a real channel with G = 2 Im h(j w)
// (h stable), the D-G condition is [n; 1]^H Pi [n; 1] < 0 with Pi = [[1, -Phi], [Phi, -1]],
// Phi = h - h~. Its J-spectral factor Psi (Pi = Psi~ diag(1, -1) Psi, Psi and Psi^-1 stable, from
// an indefinite Riccati equation) turns it into |(Psi11 n + Psi12)(Psi21 n + Psi22)^-1| < 1, a
// linear fractional map of n that closes around the plant's channel as a stable two-port.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::robust {

struct GScalingTransform {
    lti::StateSpace psi;       // inputs (n, 1), outputs (c, d): the J-spectral factor
    lti::StateSpace twoPort;   // inputs (v, z), outputs (c, w); with z = n w it maps v -> c
};

// h: stable SISO, strictly proper. Throws std::invalid_argument otherwise, std::runtime_error when
// the factorisation or the stability of the two-port fails.
GScalingTransform gScalingTransform(const lti::StateSpace& h);

}  // namespace avcosim::robust
