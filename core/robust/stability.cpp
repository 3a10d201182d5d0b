#include "core/robust/stability.hpp"

#include <limits>
#include <stdexcept>

namespace avcosim::robust {

double spectralAbscissa(const Eigen::MatrixXd& A) {
    if (A.rows() == 0) return -std::numeric_limits<double>::infinity();
    if (!A.allFinite()) throw std::invalid_argument("spectralAbscissa: A has NaN or infinite entries");
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
    if (eig.info() != Eigen::Success) throw std::runtime_error("spectralAbscissa: eigenvalues did not converge");
    return eig.eigenvalues().real().maxCoeff();
}

void requireContinuous(const lti::StateSpace& sys, const std::string& what) {
    sys.validate();
    if (sys.isDiscrete()) throw std::invalid_argument(what + ": only continuous-time systems are handled");
}

}  // namespace avcosim::robust
