// Real parameters pulled out of a state-space model into a linear fractional form, each as a
// scalar repeated as often as the rank of the way it enters the matrices.
//
// This is the piece of an uncertain-system type that the robust study needs and core/robust does
// not offer yet; it handles models that are affine in the parameters (as the three-cart
// generalized plant is in k and b) and says so when a model is not.
#pragma once

#include "lti/state_space.hpp"

#include <functional>
#include <string>
#include <vector>

namespace avcosim::robust_problem {

struct PulledOutParameter {
    std::string name;
    Eigen::Index multiplicity = 0;
};

struct RealParameterLft {
    // [w_1, ..., w_p, inputs] -> [z_1, ..., z_p, outputs], where parameter i owns `multiplicity`
    // channels named "<name>_w1", ... and "<name>_z1", ...; closing w_i = delta_i z_i gives
    // model(delta) exactly.
    lti::StateSpace lft;
    std::vector<PulledOutParameter> parameters;
    Eigen::Index channels() const;  // sum of the multiplicities
};

// model(deltas) is the system at normalised deviations (deltas.size() == names.size(), each in
// [-1, 1]); model(0) is the nominal one. M(delta) = [A B; C D] must be affine in delta: the
// change of M for delta_i = 1 is factored as L_i R_i by its singular values (rank relative to
// 1e-10 of its norm), so w_i enters through L_i and z_i = R_i [x; v]. Throws
// std::invalid_argument when a parameter changes the dimensions or the model is not affine in it
// (checked at delta_i = -1).
RealParameterLft pullOutRealParameters(const std::function<lti::StateSpace(const std::vector<double>&)>& model,
                                       const std::vector<std::string>& names);

}  // namespace avcosim::robust_problem
