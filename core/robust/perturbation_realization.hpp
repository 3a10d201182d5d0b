// Turning a structured perturbation found at one frequency (a mu lower bound's certificate) into
// members of the uncertainty set: real parameter values and stable dynamic blocks.
#pragma once

#include "core/robust/uncertain_system.hpp"

namespace avcosim::robust {

// A stable real system Delta(s) with Delta(j omega) = delta and ||Delta||_inf = sigma_max(delta):
// delta must have rank one (u v^H), realised as u(s) v(s)^H where every entry is a first-order
// all-pass (or a constant) interpolating the entry's phase, so that |u(jw)| and |v(jw)| keep
// their norms at every frequency. At omega = 0, delta must be real. Throws
// std::invalid_argument for a rank above one or a complex delta at omega = 0.
lti::StateSpace interpolatingAllPass(const Eigen::MatrixXcd& delta, double omega);

// The element values of a normalised structured delta (in the Delta-channel order of `system`,
// as muLowerBound returns it): real parameters at valueAt(delta_i) (the repeated diagonal must
// agree), dynamic blocks by interpolatingAllPass scaled by their bounds.
UncertainValues realizePerturbation(const UncertainSystem& system, const Eigen::MatrixXcd& delta, double omega);

}  // namespace avcosim::robust
