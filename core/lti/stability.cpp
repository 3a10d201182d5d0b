#include "core/lti/stability.hpp"

#include <stdexcept>

namespace avcosim::lti {

Eigen::VectorXcd poles(const StateSpace& sys) {
    sys.validate();
    if (sys.states() == 0) return {};
    if (!sys.A.allFinite()) throw std::invalid_argument("poles: A holds NaN or Inf");
    Eigen::EigenSolver<Eigen::MatrixXd> solver(sys.A, false);
    if (solver.info() != Eigen::Success) throw std::runtime_error("poles: the eigenvalue iteration did not converge");
    return solver.eigenvalues();
}

bool isStable(const StateSpace& sys, double margin) {
    const Eigen::VectorXcd p = poles(sys);
    if (p.size() == 0) return true;
    if (sys.isDiscrete()) return p.cwiseAbs().maxCoeff() < 1.0 - margin;
    return p.real().maxCoeff() < -margin;
}

}  // namespace avcosim::lti
