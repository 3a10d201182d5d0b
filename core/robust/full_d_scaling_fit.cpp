#include "core/robust/full_d_scaling_fit.hpp"

#include "core/robust/parallel_for.hpp"
#include "core/robust/soft_max_minimizer.hpp"
#include "core/robust/stability.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

// The peak is minimised through soft maxima at falling temperatures, as in dg_scaling_fit.
constexpr std::array<double, 3> kTemperatures = {0.05, 0.01, 0.002};
constexpr int kIterationsPerStage = 150;
// Ridge towards the identity mixing: among near-equal peaks, the smaller change.
constexpr double kRidge = 1e-4;
// Halvings towards the identity tried when a mixing comes out non-minimum-phase.
constexpr int kMinimumPhaseAttempts = 20;

// The parameters of each block: D0 (r x r, column-major), then C_p (r x r) per pole.
struct Problem {
    const std::vector<MatrixXcd>& N;
    const std::vector<double>& frequencies;
    const std::vector<std::pair<Index, Index>>& blocks;
    const std::vector<double>& poles;
    Index perBlock(Index r) const { return r * r * Index(1 + poles.size()); }
};

MatrixXcd mixingAt(const Problem& problem, const Eigen::VectorXd& x, std::size_t k) {
    const Index n = problem.N[k].rows();
    MatrixXcd T = MatrixXcd::Identity(n, n);
    Index at = 0;
    for (const auto& [first, r] : problem.blocks) {
        MatrixXcd Tb = Eigen::Map<const MatrixXd>(x.data() + at, r, r).cast<cd>();
        for (std::size_t p = 0; p < problem.poles.size(); ++p)
            Tb += Eigen::Map<const MatrixXd>(x.data() + at + r * r * Index(p + 1), r, r).cast<cd>() /
                  cd(problem.poles[p], problem.frequencies[k]);
        T.block(first, first, r, r) = Tb;
        at += problem.perBlock(r);
    }
    return T;
}

// The soft maximum of sigma_max(T N T^-1) and its gradient: with top singular vectors u, v and
// S = T N T^-1, dS = dT T^-1 S - S dT T^-1, so d sigma = sigma Re(u^H dT T^-1 u - v^H dT T^-1 v).
Objective evaluate(const Problem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& identity, double tau) {
    std::vector<double> norms(problem.N.size());
    std::vector<Eigen::VectorXd> gradients(problem.N.size());
    parallelFor(problem.N.size(), [&](std::size_t k) {
        const MatrixXcd T = mixingAt(problem, x, k);
        const Eigen::PartialPivLU<MatrixXcd> lu(T);
        const Eigen::JacobiSVD<MatrixXcd> svd(T * problem.N[k] * lu.inverse(), Eigen::ComputeThinU | Eigen::ComputeThinV);
        const double sigma = svd.singularValues()(0);
        norms[k] = sigma;
        const Eigen::VectorXcd u = svd.matrixU().col(0), v = svd.matrixV().col(0);
        const Eigen::VectorXcd a = lu.solve(u), b = lu.solve(v);
        gradients[k] = Eigen::VectorXd::Zero(x.size());
        Index at = 0;
        for (const auto& [first, r] : problem.blocks) {
            for (Index j = 0; j < r; ++j)
                for (Index i = 0; i < r; ++i) {
                    const cd perUnit =
                        sigma * (std::conj(u(first + i)) * a(first + j) - std::conj(v(first + i)) * b(first + j));
                    gradients[k](at + i + j * r) = perUnit.real();
                    for (std::size_t p = 0; p < problem.poles.size(); ++p)
                        gradients[k](at + r * r * Index(p + 1) + i + j * r) =
                            (perUnit / cd(problem.poles[p], problem.frequencies[k])).real();
                }
            at += problem.perBlock(r);
        }
    });
    Objective o = softMaximum(norms, gradients, tau);
    o.value += kRidge * (x - identity).squaredNorm();
    o.gradient += 2.0 * kRidge * (x - identity);
    return o;
}

// T_b and T_b^-1 as systems (states: r per pole); false when T_b is not minimum phase.
bool realise(const Eigen::VectorXd& x, Index at, Index r, const std::vector<double>& poles, lti::StateSpace& T,
             lti::StateSpace& inverse) {
    const Index n = r * Index(poles.size());
    T.A = MatrixXd::Zero(n, n);
    T.B.resize(n, r);
    T.C.resize(r, n);
    for (std::size_t p = 0; p < poles.size(); ++p) {
        const Index o = Index(p) * r;
        T.A.block(o, o, r, r).diagonal().setConstant(-poles[p]);
        T.B.block(o, 0, r, r).setIdentity();
        T.C.block(0, o, r, r) = Eigen::Map<const MatrixXd>(x.data() + at + r * r * Index(p + 1), r, r);
    }
    T.D = Eigen::Map<const MatrixXd>(x.data() + at, r, r);
    const Eigen::FullPivLU<MatrixXd> lu(T.D);
    if (!lu.isInvertible()) return false;
    const MatrixXd Dinverse = lu.inverse();
    inverse.A = T.A - T.B * Dinverse * T.C;
    inverse.B = T.B * Dinverse;
    inverse.C = -Dinverse * T.C;
    inverse.D = Dinverse;
    return n == 0 || spectralAbscissa(inverse.A) < 0.0;
}

void check(const std::vector<MatrixXcd>& N, const std::vector<double>& frequencies,
           const std::vector<std::pair<Index, Index>>& blocks, const std::vector<double>& poles) {
    if (N.empty() || N.size() != frequencies.size())
        throw std::invalid_argument("fitFullDScaling: one matrix per frequency, and at least one");
    for (std::size_t k = 0; k < N.size(); ++k)
        if (N[k].rows() != N[k].cols() || N[k].rows() != N.front().rows() || !N[k].allFinite() ||
            !(frequencies[k] > 0.0) || !std::isfinite(frequencies[k]))
            throw std::invalid_argument("fitFullDScaling: square finite matrices of one size, at positive frequencies");
    Index end = 0;
    for (const auto& [first, r] : blocks) {
        if (first < end || r < 1 || first + r > N.front().rows())
            throw std::invalid_argument("fitFullDScaling: blocks must lie in N, in order, without overlap");
        end = first + r;
    }
    for (double p : poles)
        if (!(p > 0.0) || !std::isfinite(p)) throw std::invalid_argument("fitFullDScaling: poles must be positive");
}

}  // namespace

FullDScaling fitFullDScaling(const std::vector<MatrixXcd>& N, const std::vector<double>& frequencies,
                             const std::vector<std::pair<Index, Index>>& blocks, const std::vector<double>& poles) {
    check(N, frequencies, blocks, poles);
    const Problem problem{N, frequencies, blocks, poles};
    Index size = 0;
    for (const auto& [first, r] : blocks) size += problem.perBlock(r);
    Eigen::VectorXd identity = Eigen::VectorXd::Zero(size);
    Index at = 0;
    for (const auto& [first, r] : blocks) {
        for (Index i = 0; i < r; ++i) identity(at + i + i * r) = 1.0;
        at += problem.perBlock(r);
    }
    FullDScaling result;
    result.peakBefore = evaluate(problem, identity, identity, kTemperatures.back()).peak;
    Eigen::VectorXd x = identity;
    if (size > 0)
        for (double tau : kTemperatures)
            x = minimizeByBfgs([&](const Eigen::VectorXd& y) { return evaluate(problem, y, identity, tau); }, x,
                               kIterationsPerStage);
    // A zero of T_b in the right half-plane would make T_b^-1 unstable: back towards the identity
    // (minimum phase) until every block is minimum phase.
    for (int attempt = 0;; ++attempt) {
        result.factors.clear();
        result.inverses.clear();
        bool minimumPhase = true;
        at = 0;
        for (const auto& [first, r] : blocks) {
            lti::StateSpace T, inverse;
            minimumPhase = realise(x, at, r, poles, T, inverse) && minimumPhase;
            result.factors.push_back(T);
            result.inverses.push_back(inverse);
            at += problem.perBlock(r);
        }
        if (minimumPhase) break;
        x = attempt + 1 < kMinimumPhaseAttempts ? identity + 0.5 * (x - identity) : identity;
    }
    result.peak = evaluate(problem, x, identity, kTemperatures.back()).peak;
    return result;
}

}  // namespace avcosim::robust
