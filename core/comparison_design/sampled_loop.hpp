// The loop of a continuous plant and a continuous controller as the co-simulation runs it at a
// fixed communication step h with Gauss-Seidel ordering, plant first: the plant holds u(t_n) over
// [t_n, t_n+1] (exact zero-order hold), then the controller advances over the same step with the
// measurements of t_n+1 held (its exact held-input map) and outputs u(t_n+1) = Ck xk + Dk y(t_n+1).
// The continuous closed loop being stable says nothing about this one; its spectral radius does.
#pragma once

#include "core/lti/state_space.hpp"

#include <string>
#include <vector>

namespace avcosim::comparison_design {

// Largest |eigenvalue| of the sampled loop's state map [x_plant; x_controller] (< 1: stable).
// plant: continuous; its input `control` is driven by the controller's single output, and the
// controller's inputs are the plant outputs `measurements`, in order. Throws
// std::invalid_argument when a name is unknown, the sizes disagree, or the control reaches a
// measurement directly (the ordering would then need the controller's output within the step).
double sampledLoopSpectralRadius(const lti::StateSpace& plant, const std::string& control,
                                 const std::vector<std::string>& measurements, const lti::StateSpace& controller,
                                 double h);

}  // namespace avcosim::comparison_design
