#include "core/plant/linear_models.hpp"

#include <string>

namespace avcosim::plant {

namespace {

std::vector<std::string> numbered(const std::string& prefix, Eigen::Index n) {
    std::vector<std::string> names;
    for (Eigen::Index i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
    return names;
}

// Adds a spring's coefficient c between two ends to the matrix the way Annex A writes it: the
// diagonal entries are sums over the attached springs, the coupling entries the coefficient itself.
void assemble(Eigen::MatrixXd& matrix, const Structure& s, const Spring& spring, double c) {
    const bool fromCart = spring.from != s.ground, toCart = spring.to != s.ground;
    const auto i = fromCart ? static_cast<Eigen::Index>(s.cartIndex(spring.from)) : -1;
    const auto j = toCart ? static_cast<Eigen::Index>(s.cartIndex(spring.to)) : -1;
    if (fromCart) matrix(i, i) += c;
    if (toCart) matrix(j, j) += c;
    if (fromCart && toCart) {
        matrix(i, j) -= c;
        matrix(j, i) -= c;
    }
}

}  // namespace

lti::StateSpace mechanicalModel(const Structure& s) {
    s.validate();
    const auto n = static_cast<Eigen::Index>(s.carts.size());
    Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(n, n), damping = Eigen::MatrixXd::Zero(n, n);
    for (const auto& spring : s.springs) {
        assemble(stiffness, s, spring, spring.stiffness);
        assemble(damping, s, spring, spring.damping);
    }

    lti::StateSpace sys;
    sys.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    sys.A.topRightCorner(n, n).setIdentity();
    // Row by row, -(k1 + k2)/m1 and k2/m1 as in the study: negate first, then divide by the mass,
    // so that the entries equal the study's expressions to the last bit.
    for (Eigen::Index i = 0; i < n; ++i) {
        const double m = s.carts[static_cast<std::size_t>(i)].mass;
        for (Eigen::Index j = 0; j < n; ++j) {
            sys.A(n + i, j) = -stiffness(i, j) / m;
            sys.A(n + i, n + j) = -damping(i, j) / m;
        }
    }
    sys.B = Eigen::MatrixXd::Zero(2 * n, 2);
    const auto actuated = static_cast<Eigen::Index>(s.cartIndex(s.actuator.cart));
    const auto disturbed = static_cast<Eigen::Index>(s.cartIndex(s.disturbanceCart));
    sys.B(n + actuated, 0) = 1.0 / s.carts[static_cast<std::size_t>(actuated)].mass;
    sys.B(n + disturbed, 1) = 1.0 / s.carts[static_cast<std::size_t>(disturbed)].mass;

    sys.C.resize(3 * n, 2 * n);
    sys.C << Eigen::MatrixXd::Identity(2 * n, 2 * n), sys.A.bottomRows(n);
    sys.D = Eigen::MatrixXd::Zero(3 * n, 2);
    sys.D.bottomRows(n) = sys.B.bottomRows(n);

    sys.inputs = {"fs", "ds"};
    for (const auto* prefix : {"x", "v", "a"})
        for (auto& name : numbered(prefix, n)) sys.outputs.push_back(name);
    sys.validate();
    return sys;
}

lti::StateSpace plantModel(const Structure& s) {
    const auto mech = mechanicalModel(s);
    const auto n = mech.states();  // 2 x carts
    const auto outputs = mech.C.rows();
    const double gain = s.actuator.gain, pole = s.actuator.pole;

    // fa' = -pole fa + gain u; fs = fa drives the carts through B's first column.
    lti::StateSpace sys;
    sys.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
    sys.A.topLeftCorner(n, n) = mech.A;
    sys.A.topRightCorner(n, 1) = mech.B.col(0);
    sys.A(n, n) = -pole;
    sys.B = Eigen::MatrixXd::Zero(n + 1, 2);
    sys.B(n, 0) = gain;
    sys.B.topRightCorner(n, 1) = mech.B.col(1);

    sys.C = Eigen::MatrixXd::Zero(outputs + 1, n + 1);
    sys.C.topLeftCorner(outputs, n) = mech.C;
    sys.C.topRightCorner(outputs, 1) = mech.D.col(0);
    sys.C(outputs, n) = 1.0;
    sys.D = Eigen::MatrixXd::Zero(outputs + 1, 2);
    sys.D.topRightCorner(outputs, 1) = mech.D.col(1);

    sys.inputs = {"u", "d"};
    sys.outputs = mech.outputs;
    sys.outputs.push_back("fs");
    sys.validate();
    return sys;
}

}  // namespace avcosim::plant
