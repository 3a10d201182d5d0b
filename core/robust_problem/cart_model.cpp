#include "core/robust_problem/cart_model.hpp"

#include "core/plant/linear_models.hpp"

#include <algorithm>
#include <stdexcept>

namespace avcosim::robust_problem {

namespace {

Eigen::Index cartOfAccelerometer(const plant::Structure& s, const std::string& name) {
    const auto it = std::find_if(s.accelerometers.begin(), s.accelerometers.end(),
                                 [&](const plant::Accelerometer& a) { return a.name == name; });
    if (it == s.accelerometers.end())
        throw std::invalid_argument("structure '" + s.name + "' has no accelerometer '" + name +
                                    "', which the robust study measures");
    return static_cast<Eigen::Index>(s.cartIndex(it->cart));
}

}  // namespace

lti::StateSpace studyCartModel(const plant::Structure& structure, AccelerationModel accelerations) {
    const lti::StateSpace mech = plant::mechanicalModel(structure);
    const Eigen::Index n = mech.states() / 2;
    const Eigen::Index cart2 = cartOfAccelerometer(structure, "am2");
    const Eigen::Index cart3 = cartOfAccelerometer(structure, "am3");
    lti::StateSpace sys;
    sys.A = mech.A;
    sys.B = mech.B;
    sys.C.resize(3, mech.states());
    sys.C << mech.C.row(cart2), mech.A.row(n + cart2), mech.A.row(n + cart3);
    sys.D = Eigen::MatrixXd::Zero(3, 2);
    if (accelerations == AccelerationModel::WithForceTerms) {
        // mechanicalModel's outputs are x1..xn, v1..vn, a1..an; its D holds the force terms of a1..an.
        sys.D.row(1) = mech.D.row(2 * n + cart2);
        sys.D.row(2) = mech.D.row(2 * n + cart3);
    }
    sys.inputs = mech.inputs;  // fs, ds
    sys.outputs = {"xm2", "am2", "am3"};
    return sys;
}

}  // namespace avcosim::robust_problem
