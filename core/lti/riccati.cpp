#include "core/lti/riccati.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
// LAPACK real Schur factorisation with eigenvalue ordering (Fortran, column-major, LOGICAL = int).
using LapackSelect = int (*)(const double* wr, const double* wi);
void dgees_(const char* jobvs, const char* sort, LapackSelect select, const int* n, double* a, const int* lda,
            int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work, const int* lwork,
            int* bwork, int* info, std::size_t jobvsLength, std::size_t sortLength);
}

namespace avcosim::lti {
namespace {

using Eigen::MatrixXd;

int stableEigenvalue(const double* wr, const double*) { return *wr < 0.0 ? 1 : 0; }

void requireShape(const MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const char* name) {
    if (M.rows() != rows || M.cols() != cols)
        throw std::invalid_argument(std::string("solveCare: ") + name + " is " + std::to_string(M.rows()) + "x" +
                                    std::to_string(M.cols()) + ", expected " + std::to_string(rows) + "x" +
                                    std::to_string(cols));
}

// Orthogonal Schur vectors of H, stable eigenvalues first; stableCount is how many there are, or
// -1 when some eigenvalue lies too close to the imaginary axis to be classified.
MatrixXd orderedSchurVectors(MatrixXd H, int& stableCount) {
    const int n = static_cast<int>(H.rows());
    MatrixXd vectors(n, n);
    std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
    std::vector<int> bwork(static_cast<std::size_t>(n));
    int lwork = -1, info = 0;
    double optimal = 0.0;
    dgees_("V", "S", stableEigenvalue, &n, H.data(), &n, &stableCount, wr.data(), wi.data(), vectors.data(), &n,
           &optimal, &lwork, bwork.data(), &info, 1, 1);
    lwork = static_cast<int>(optimal);
    std::vector<double> work(static_cast<std::size_t>(lwork));
    dgees_("V", "S", stableEigenvalue, &n, H.data(), &n, &stableCount, wr.data(), wi.data(), vectors.data(), &n,
           work.data(), &lwork, bwork.data(), &info, 1, 1);
    if (info != 0)
        throw std::runtime_error("solveCare: LAPACK dgees failed on the Hamiltonian (info = " + std::to_string(info) +
                                 ")");
    // Eigenvalues this close to the axis cannot be split reliably into stable and unstable ones.
    const double scale = H.cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i)
        if (std::abs(wr[static_cast<std::size_t>(i)]) <= 1e-10 * scale) stableCount = -1;
    return vectors;
}

// The stabilising solution for symmetric invertible R; R must be positive definite when
// requirePositiveR (the control problems), may be indefinite otherwise (J-spectral factors).
MatrixXd stabilisingSolution(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                             const MatrixXd& N, bool requirePositiveR) {
    const auto n = A.rows(), m = B.cols();
    requireShape(A, n, n, "A");
    requireShape(B, n, m, "B");
    requireShape(Q, n, n, "Q");
    requireShape(R, m, m, "R");
    const MatrixXd cross = N.size() == 0 ? MatrixXd::Zero(n, m) : N;
    requireShape(cross, n, m, "N");
    for (const auto* M : {&A, &B, &Q, &R, &cross})
        if (!M->allFinite()) throw std::invalid_argument("solveCare: an argument holds NaN or Inf");
    if ((Q - Q.transpose()).norm() > 1e-12 * (1.0 + Q.norm()) || (R - R.transpose()).norm() > 1e-12 * (1.0 + R.norm()))
        throw std::invalid_argument("solveCare: Q and R must be symmetric");
    if (requirePositiveR && Eigen::LLT<MatrixXd>(R).info() != Eigen::Success)
        throw std::invalid_argument("solveCare: R is not positive definite");
    const Eigen::FullPivLU<MatrixXd> rFactor(R);
    if (!rFactor.isInvertible()) throw std::invalid_argument("solveCare: R is singular");
    if (n == 0) return MatrixXd(0, 0);

    // Remove the cross term: A - B R^-1 N', Q - N R^-1 N'.
    const MatrixXd Abar = A - B * rFactor.solve(cross.transpose());
    const MatrixXd Qbar = Q - cross * rFactor.solve(cross.transpose());
    MatrixXd H(2 * n, 2 * n);
    H << Abar, -B * rFactor.solve(B.transpose()), -Qbar, -Abar.transpose();

    int stableCount = 0;
    const MatrixXd U = orderedSchurVectors(H, stableCount);
    if (stableCount != n)
        throw std::runtime_error("solveCare: no stabilising solution: the Hamiltonian has eigenvalues on the "
                                 "imaginary axis ((A, B) not stabilisable or (Q, A) has unobservable modes there)");
    // X = U21 U11^-1, i.e. U11' X' = U21'.
    const Eigen::PartialPivLU<MatrixXd> u11(U.topLeftCorner(n, n).transpose());
    if (!(u11.rcond() > 1e-14)) throw std::runtime_error("solveCare: the stable subspace is not a graph (U11 singular)");
    MatrixXd X = u11.solve(U.bottomLeftCorner(n, n).transpose()).transpose();
    X = 0.5 * (X + X.transpose());

    const double residual = careResidual(A, B, Q, R, cross, X);
    const double scale = 1.0 + Q.norm() + 2.0 * (A.transpose() * X).norm() +
                         (X * B * rFactor.solve(B.transpose()) * X).norm();
    if (!std::isfinite(residual) || residual > 1e-8 * scale)
        throw std::runtime_error("solveCare: residual " + std::to_string(residual) +
                                 " too large: the problem is too ill-conditioned");
    return X;
}

}  // namespace

double careResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N,
                    const MatrixXd& X) {
    const MatrixXd cross = N.size() == 0 ? MatrixXd::Zero(B.rows(), B.cols()) : N;
    const MatrixXd XBN = X * B + cross;
    return (A.transpose() * X + X * A - XBN * R.fullPivLu().solve(XBN.transpose()) + Q).norm();
}

MatrixXd solveCare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
    return stabilisingSolution(A, B, Q, R, N, true);
}

MatrixXd solveIndefiniteCare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                             const MatrixXd& N) {
    return stabilisingSolution(A, B, Q, R, N, false);
}

}  // namespace avcosim::lti
