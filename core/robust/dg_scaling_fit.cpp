#include "core/robust/dg_scaling_fit.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust/soft_max_minimizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Complex = std::complex<double>;

// Pole band: where sigma_max(N) is at least this fraction of its peak, widened by a factor.
constexpr double kBandFraction = 0.5;
constexpr double kBandWidening = 10.0;
// The peak is minimised through a soft maximum tau log sum exp(s_k / tau), tau lowered in stages.
constexpr std::array<double, 3> kTemperatures = {0.05, 0.01, 0.002};
constexpr int kIterationsPerStage = 150;
// Ridge on the parameters: among near-equal peaks, the smaller G and D change, whose
// factorisation stays well conditioned.
constexpr double kRidge = 1e-4;
// Weight of the mean over the grid of g^2 / (1 + g^2): the K-step cannot bring the bound at a
// frequency below |g| / sqrt(1 + g^2), so a G larger than the peak needs leaves it no room.
constexpr double kFloorWeight = 0.2;

struct Problem {
    const std::vector<Eigen::MatrixXcd>& N;
    std::vector<Index> rows;  // the real rows
    Eigen::MatrixXd basis;    // basis(k, p) = 2 Im(p / (j w_k + p)): g = basis c
    // D adjustment: log d of the rows of group q is sum_p e_qp bump(k, p) (no groups: D kept).
    std::vector<int> groupOfRow;
    int groups = 0;
    Eigen::MatrixXd bumps;
    Index poles() const { return basis.cols(); }
    Index gParameters() const { return Index(rows.size()) * poles(); }
};

// log d of every row of N at grid point k (zero beyond the rows of Delta).
Eigen::VectorXd logD(const Problem& problem, const Eigen::VectorXd& x, Index k) {
    Eigen::VectorXd logd = Eigen::VectorXd::Zero(problem.N[k].rows());
    for (std::size_t i = 0; i < problem.groupOfRow.size(); ++i)
        logd(Index(i)) = problem.bumps.row(k).dot(
            x.segment(problem.gParameters() + problem.groupOfRow[i] * problem.bumps.cols(), problem.bumps.cols()));
    return logd;
}

Eigen::VectorXd gValues(const Problem& problem, const Eigen::VectorXd& x, Index k) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(problem.N[k].rows());
    for (std::size_t r = 0; r < problem.rows.size(); ++r)
        g(problem.rows[r]) = problem.basis.row(k).dot(x.segment(Index(r) * problem.poles(), problem.poles()));
    return g;
}

// The soft maximum of the bound over the grid and its gradient in the c's: with T = (N - jG) S,
// S = (I + G^2)^(-1/2) and top singular vectors u, v, d sigma = Re(u^H dT v).
Objective evaluate(const Problem& problem, const Eigen::VectorXd& x, double tau) {
    const std::size_t K = problem.N.size();
    const Index P = problem.poles();
    std::vector<double> norms(K);
    std::vector<Eigen::VectorXd> gradients(K), gs(K);
    parallelFor(K, [&](std::size_t k) {
        gs[k] = gValues(problem, x, Index(k));
        const Eigen::VectorXd& g = gs[k];
        const Eigen::VectorXd S = (Eigen::VectorXd::Ones(g.size()) + g.cwiseAbs2()).cwiseSqrt().cwiseInverse();
        const Eigen::VectorXd d = logD(problem, x, Index(k)).array().exp().matrix();
        const Eigen::MatrixXcd scaledN = d.asDiagonal() * problem.N[k] * d.cwiseInverse().asDiagonal();
        Eigen::MatrixXcd shifted = scaledN;
        shifted.diagonal() -= Complex(0.0, 1.0) * g;
        const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(shifted * S.asDiagonal(), Eigen::ComputeFullU | Eigen::ComputeFullV);
        norms[k] = svd.singularValues()(0);
        const Eigen::VectorXcd u = svd.matrixU().col(0), v = svd.matrixV().col(0);
        const Eigen::VectorXcd w = shifted.adjoint() * u;
        gradients[k] = Eigen::VectorXd::Zero(x.size());
        for (std::size_t r = 0; r < problem.rows.size(); ++r) {
            const Index i = problem.rows[r];
            // dT v = (-j dg S_i + (N - jG) e_i dS_i) v_i with dS_i = -g_i S_i^3 dg.
            const Complex perUnitG = (-Complex(0.0, 1.0) * std::conj(u(i)) * S(i) -
                                      std::conj(w(i)) * g(i) * S(i) * S(i) * S(i)) * v(i);
            gradients[k].segment(Index(r) * P, P) = perUnitG.real() * problem.basis.row(Index(k)).transpose();
        }
        // d T / d log d_i = (e_i e_i' N' - N' e_i e_i') S with N' the D-scaled N (jG commutes).
        const Eigen::VectorXcd NSv = scaledN * S.asDiagonal() * v;
        const Eigen::RowVectorXcd uN = u.adjoint() * scaledN;
        for (std::size_t i = 0; i < problem.groupOfRow.size(); ++i) {
            const double perUnitLogD = (std::conj(u(Index(i))) * NSv(Index(i)) - uN(Index(i)) * S(Index(i)) * v(Index(i))).real();
            gradients[k].segment(problem.gParameters() + problem.groupOfRow[i] * problem.bumps.cols(), problem.bumps.cols()) +=
                perUnitLogD * problem.bumps.row(Index(k)).transpose();
        }
    });
    Objective e = softMaximum(norms, gradients, tau);
    e.value += kRidge * x.squaredNorm();
    e.gradient += 2.0 * kRidge * x;
    for (std::size_t k = 0; k < K; ++k) {
        for (std::size_t r = 0; r < problem.rows.size(); ++r) {
            const double gi = gs[k](problem.rows[r]);
            e.value += kFloorWeight * gi * gi / (1.0 + gi * gi) / double(K);
            e.gradient.segment(Index(r) * P, P) += kFloorWeight * 2.0 * gi / std::pow(1.0 + gi * gi, 2) / double(K) *
                                                   problem.basis.row(Index(k)).transpose();
        }
    }
    return e;
}

}  // namespace

double dgScaledNorm(const Eigen::MatrixXcd& N, const Eigen::VectorXd& g) {
    const Eigen::VectorXd S = (Eigen::VectorXd::Ones(g.size()) + g.cwiseAbs2()).cwiseSqrt().cwiseInverse();
    Eigen::MatrixXcd shifted = N;
    shifted.diagonal() -= Complex(0.0, 1.0) * g;
    return maxSingularValue(shifted * S.asDiagonal());
}

double gOf(const lti::StateSpace& h, double frequency) { return 2.0 * lti::freqResponse(h, frequency)(0, 0).imag(); }

DgScaling fitDgScaling(const std::vector<Eigen::MatrixXcd>& N, const std::vector<double>& frequencies,
                     const std::vector<bool>& realRows, int poles, const std::vector<int>& dGroups) {
    if (N.empty() || N.size() != frequencies.size())
        throw std::invalid_argument("fitDgScaling: one matrix per frequency, and at least one");
    if (poles < 1) throw std::invalid_argument("fitDgScaling: at least one pole");
    for (const auto& n : N)
        if (n.rows() != n.cols() || n.rows() < Index(realRows.size()))
            throw std::invalid_argument("fitDgScaling: the matrices must be square and cover every row of Delta");
    if (!dGroups.empty() && (dGroups.size() != realRows.size() || *std::min_element(dGroups.begin(), dGroups.end()) < 0))
        throw std::invalid_argument("fitDgScaling: one non-negative D group per row of Delta");
    Problem problem{N, {}, {}, dGroups, dGroups.empty() ? 0 : *std::max_element(dGroups.begin(), dGroups.end()) + 1, {}};
    for (std::size_t i = 0; i < realRows.size(); ++i)
        if (realRows[i]) problem.rows.push_back(Index(i));

    DgScaling result;
    std::vector<double> unscaled(N.size());
    for (std::size_t k = 0; k < N.size(); ++k) unscaled[k] = maxSingularValue(N[k]);
    result.peakWithoutG = *std::max_element(unscaled.begin(), unscaled.end());
    double lo = INFINITY, hi = 0.0;
    for (std::size_t k = 0; k < N.size(); ++k)
        if (unscaled[k] >= kBandFraction * result.peakWithoutG) {
            lo = std::min(lo, frequencies[k]);
            hi = std::max(hi, frequencies[k]);
        }
    lo = std::max(lo / kBandWidening, frequencies.front());
    hi = std::min(hi * kBandWidening, frequencies.back());
    result.poles.resize(poles);
    for (int p = 0; p < poles; ++p)
        result.poles(p) = poles == 1 ? std::sqrt(lo * hi) : lo * std::pow(hi / lo, double(p) / (poles - 1));
    problem.basis.resize(Index(N.size()), poles);
    for (std::size_t k = 0; k < N.size(); ++k)
        for (int p = 0; p < poles; ++p)
            problem.basis(Index(k), p) = 2.0 * (result.poles(p) / Complex(result.poles(p), frequencies[k])).imag();

    // D bumps: Gaussians in log frequency at the poles, as wide as their spacing.
    const double width = poles == 1 ? 1.0 : std::log10(hi / lo) / (poles - 1);
    problem.bumps.resize(Index(N.size()), poles);
    for (std::size_t k = 0; k < N.size(); ++k)
        for (int p = 0; p < poles; ++p) {
            const double decades = std::log10(frequencies[k] / result.poles(p)) / width;
            problem.bumps(Index(k), p) = std::exp(-0.5 * decades * decades);
        }

    Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.gParameters() + problem.groups * poles);
    if (x.size() > 0)
        for (double tau : kTemperatures)
            x = minimizeByBfgs([&](const Eigen::VectorXd& y) { return evaluate(problem, y, tau); }, x, kIterationsPerStage);
    result.peak = evaluate(problem, x, kTemperatures.back()).peak;
    for (std::size_t k = 0; k < N.size(); ++k) result.dFactors.push_back(logD(problem, x, Index(k)).head(realRows.size()).array().exp().matrix());

    std::size_t r = 0;
    for (bool real : realRows) {
        if (!real) {
            result.h.emplace_back();
            continue;
        }
        lti::StateSpace h;
        h.A = -result.poles.asDiagonal().toDenseMatrix();
        h.B = Eigen::MatrixXd::Ones(poles, 1);
        h.C = x.segment(Index(r++) * poles, poles).cwiseProduct(result.poles).transpose();
        h.D = Eigen::MatrixXd::Zero(1, 1);
        result.h.push_back(h);
    }
    return result;
}

}  // namespace avcosim::robust
