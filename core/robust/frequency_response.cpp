#include "core/robust/frequency_response.hpp"

#include "core/robust/stability.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::robust {

namespace {

std::domain_error poleAt(double omega) {
    return std::domain_error("FrequencyResponse: j*" + std::to_string(omega) +
                             " is a pole of the system to working precision");
}

}  // namespace

FrequencyResponse::FrequencyResponse(const lti::StateSpace& sys) {
    requireContinuous(sys, "FrequencyResponse");
    if (!sys.A.allFinite() || !sys.B.allFinite() || !sys.C.allFinite() || !sys.D.allFinite())
        throw std::invalid_argument("FrequencyResponse: the system has NaN or infinite entries");
    D_ = sys.D;
    if (sys.states() == 0) {
        H_.resize(0, 0);
        Bq_.resize(0, sys.B.cols());
        Cq_.resize(sys.C.rows(), 0);
        return;
    }
    const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(sys.A);
    const Eigen::MatrixXd Q = hess.matrixQ();
    H_ = hess.matrixH();
    Bq_ = Q.transpose() * sys.B;
    Cq_ = sys.C * Q;
}

Eigen::MatrixXcd FrequencyResponse::at(double omega) const {
    const Eigen::Index n = H_.rows();
    if (std::isinf(omega) || n == 0) return D_.cast<std::complex<double>>();
    // Gaussian elimination of the Hessenberg matrix (j omega I - H): only one subdiagonal entry
    // per column, with partial pivoting between the two candidate rows.
    Eigen::MatrixXcd M = -H_.cast<std::complex<double>>();
    M.diagonal().array() += std::complex<double>(0.0, omega);
    Eigen::MatrixXcd X = Bq_.cast<std::complex<double>>();
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        if (std::abs(M(k + 1, k)) > std::abs(M(k, k))) {
            M.row(k).swap(M.row(k + 1));
            X.row(k).swap(X.row(k + 1));
        }
        if (M(k, k) == 0.0) continue;  // column already zero below the diagonal
        const std::complex<double> factor = M(k + 1, k) / M(k, k);
        M.row(k + 1).tail(n - k) -= factor * M.row(k).tail(n - k);
        X.row(k + 1) -= factor * X.row(k);
    }
    // Only an exactly zero pivot or an overflowing solution counts as a pole: a threshold relative
    // to the largest entry of H wrongly rejects slow stable poles of badly scaled systems (a
    // D-scaled plant has entries from 1e-6 to 1e8), whose responses are large but accurate.
    for (Eigen::Index k = 0; k < n; ++k)
        if (M(k, k) == 0.0) throw poleAt(omega);
    M.triangularView<Eigen::Upper>().solveInPlace(X);
    if (!X.allFinite()) throw poleAt(omega);
    return Cq_.cast<std::complex<double>>() * X + D_.cast<std::complex<double>>();
}

double FrequencyResponse::maxSingularValue(double omega) const {
    return robust::maxSingularValue(at(omega));
}

double maxSingularValue(const Eigen::MatrixXcd& m) {
    if (m.size() == 0) return 0.0;
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(0);
}

}  // namespace avcosim::robust
