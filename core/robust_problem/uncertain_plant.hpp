// The robust study's uncertain generalized plant (core/robust's UncertainSystem): the real
// parameters (k and b, or the eight spring values) pulled out with the multiplicity the rank
// gives, and the two weighted dynamic uncertainties of Annex A, deltaT (|deltaT| <= 0.4, through
// Wunmod on the force) and unc (|unc| <= 0.35, through Wunc on the actuator), as 1x1 complex blocks.
#pragma once

#include "core/plant/structure.hpp"
#include "core/robust/uncertain_system.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/real_parameter.hpp"

#include <vector>

namespace avcosim::robust_problem {

// Element names of the dynamic uncertainties.
inline constexpr const char* kDelayElement = "deltaT";
inline constexpr const char* kActuatorElement = "unc";

// Delta channels first (the parameters in the order given, then deltaT, unc); then
// [dist, noise..., u] -> [e1, e2, e3, m1, m2]. structure gives everything but the parameters.
robust::UncertainSystem uncertainGeneralizedPlant(const plant::Structure& structure,
                                                  const std::vector<RealParameter>& parameters,
                                                  SensorNoise noise = SensorNoise::Independent,
                                                  AccelerationModel accelerations = AccelerationModel::Study);

// The element values that put the parameters at the given values (physical units) and the
// dynamic uncertainties at the given systems (SISO, stable; norm <= 0.4 and <= 0.35 inside the set).
robust::UncertainValues perturbationValues(const std::vector<RealParameter>& parameters,
                                           const std::vector<double>& values, lti::StateSpace deltaT,
                                           lti::StateSpace unc);

}  // namespace avcosim::robust_problem
