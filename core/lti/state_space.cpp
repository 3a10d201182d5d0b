#include "core/lti/state_space.hpp"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace avcosim::lti {

void StateSpace::validate() const {
    const auto n = A.rows();
    auto fail = [](const std::string& what) { throw std::invalid_argument("state space: " + what); };
    if (A.cols() != n) fail("A is " + std::to_string(n) + "x" + std::to_string(A.cols()) + ", not square");
    if (B.rows() != n) fail("B has " + std::to_string(B.rows()) + " rows, A has " + std::to_string(n));
    if (C.cols() != n) fail("C has " + std::to_string(C.cols()) + " columns, A has " + std::to_string(n));
    if (D.rows() != C.rows()) fail("D has " + std::to_string(D.rows()) + " rows, C has " + std::to_string(C.rows()));
    if (D.cols() != B.cols()) fail("D has " + std::to_string(D.cols()) + " columns, B has " + std::to_string(B.cols()));
    if (!inputs.empty() && static_cast<Eigen::Index>(inputs.size()) != B.cols())
        fail(std::to_string(inputs.size()) + " input names for " + std::to_string(B.cols()) + " inputs");
    if (!outputs.empty() && static_cast<Eigen::Index>(outputs.size()) != C.rows())
        fail(std::to_string(outputs.size()) + " output names for " + std::to_string(C.rows()) + " outputs");
    if (sampleTime < 0.0) fail("negative sample time");
}

StateSpace staticGain(const Eigen::MatrixXd& K, std::vector<std::string> inputs, std::vector<std::string> outputs) {
    StateSpace sys;
    sys.A.resize(0, 0);
    sys.B.resize(0, K.cols());
    sys.C.resize(K.rows(), 0);
    sys.D = K;
    sys.inputs = std::move(inputs);
    sys.outputs = std::move(outputs);
    sys.validate();
    return sys;
}

StateSpace discretizeZoh(const StateSpace& sys, double h) {
    sys.validate();
    if (sys.isDiscrete()) throw std::invalid_argument("discretizeZoh: system is already discrete");
    if (!(h > 0.0)) throw std::invalid_argument("discretizeZoh: period must be positive");
    const auto n = sys.A.rows();
    const auto m = sys.B.cols();
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
    augmented.topLeftCorner(n, n) = sys.A * h;
    augmented.topRightCorner(n, m) = sys.B * h;
    const Eigen::MatrixXd e = augmented.exp();
    StateSpace d = sys;
    d.A = e.topLeftCorner(n, n);
    d.B = e.topRightCorner(n, m);
    d.sampleTime = h;
    return d;
}

}  // namespace avcosim::lti
