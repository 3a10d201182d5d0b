// The robust study's uncertain generalized plant as an LFT: the real parameters (k and b, or the
// eight spring values) pulled out with the multiplicity the rank gives, and the two weighted
// dynamic uncertainties (deltaT on the force, unc on the actuator) as 1x1 complex blocks. Every
// perturbation is normalised: |delta| <= 1 covers the study's ranges.
#pragma once

#include "lti/state_space.hpp"
#include "model/structure.hpp"
#include "robust/block_structure.hpp"
#include "robust_problem/generalized_plant.hpp"
#include "robust_problem/real_parameter.hpp"

#include <string>
#include <vector>

namespace avcosim::robust_problem {

struct UncertainPlant {
    // [uncertainty inputs, dist, noise..., u] -> [uncertainty outputs, e1, e2, e3, m1, m2];
    // the uncertainty channels are the real parameters' (in the order given), then wT/zT, wunc/zunc.
    lti::StateSpace lft;
    robust::BlockStructure blocks;        // RepeatedReal per parameter, then ComplexFull 1, ComplexFull 1
    std::vector<std::string> blockNames;  // parameter names, then "deltaT", "unc"
    std::vector<RealParameter> parameters;
    Eigen::Index uncertaintyChannels() const;
};

// structure gives everything but the parameters, which are pulled out around their nominal values.
UncertainPlant uncertainGeneralizedPlant(const plant::Structure& structure, const std::vector<RealParameter>& parameters,
                                         SensorNoise noise = SensorNoise::Independent);

// The same uncertainty with the real parameters taken as complex, the way complex mu-synthesis
// sees them: AB13MD has no repeated complex scalar, so a parameter of multiplicity r becomes r
// independent 1x1 complex blocks, a larger set than r repeated complex scalars (the bound stays
// valid and may be more conservative).
robust::BlockStructure complexified(const robust::BlockStructure& blocks);

// The generalized plant (without uncertainty channels) for the parameters at deltas and the
// dynamic uncertainties replaced by the given systems (SISO, continuous; norm <= 1 stays inside
// the study's set): deltaT maps zT -> wT, unc maps zunc -> wunc.
lti::StateSpace perturbedGeneralizedPlant(const plant::Structure& structure, const std::vector<RealParameter>& parameters,
                                          const std::vector<double>& deltas, lti::StateSpace deltaT, lti::StateSpace unc,
                                          SensorNoise noise = SensorNoise::Independent);

}  // namespace avcosim::robust_problem
