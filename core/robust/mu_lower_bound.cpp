#include "core/robust/mu_lower_bound.hpp"

#include "core/robust/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using cd = std::complex<double>;
using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::VectorXcd;

// A unit-size perturbation of the complex blocks and the dominant eigenvalue of M Delta.
struct ComplexCandidate {
    cd eigenvalue = 0.0;
    MatrixXcd delta;
};

// Rank-one block u v^H / (|u| |v|) (a fixed unit direction when u or v vanishes).
MatrixXcd unitRankOne(const VectorXcd& u, const VectorXcd& v) {
    const double nu = u.norm(), nv = v.norm();
    if (nu == 0.0 || nv == 0.0) {
        MatrixXcd e = MatrixXcd::Zero(u.size(), v.size());
        e(0, 0) = 1.0;
        return e;
    }
    return u * v.adjoint() / (nu * nv);
}

Index dominantIndex(const VectorXcd& values) {
    Index best = 0;
    values.cwiseAbs().maxCoeff(&best);
    return best;
}

// Power-type ascent of |lambda_max(M Delta)| over complex full blocks of unit size.
ComplexCandidate complexAscent(const MatrixXcd& M, const BlockStructure& blocks, int iterations) {
    const auto offsets = blockOffsets(blocks);
    const Eigen::JacobiSVD<MatrixXcd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const VectorXcd u = svd.matrixU().col(0), v = svd.matrixV().col(0);
    MatrixXcd delta = MatrixXcd::Zero(M.rows(), M.cols());
    // Start from the unstructured maximiser Delta = v u^H, cut into the blocks.
    for (std::size_t i = 0; i < blocks.size(); ++i)
        delta.block(offsets[i], offsets[i], blocks[i].size, blocks[i].size) =
            unitRankOne(v.segment(offsets[i], blocks[i].size), u.segment(offsets[i], blocks[i].size));
    ComplexCandidate best;
    for (int it = 0; it <= iterations; ++it) {
        const Eigen::ComplexEigenSolver<MatrixXcd> eig(M * delta);
        const Index k = dominantIndex(eig.eigenvalues());
        const cd lambda = eig.eigenvalues()(k);
        if (std::abs(lambda) > std::abs(best.eigenvalue)) best = {lambda, delta};
        if (it == iterations || std::abs(lambda) == 0.0) break;
        // Left eigenvector y^H = row k of X^-1; q = M^H y gives d lambda = q^H dDelta x / (y^H x).
        const MatrixXcd X = eig.eigenvectors();
        const VectorXcd x = X.col(k);
        const VectorXcd y = X.inverse().row(k).adjoint();
        const VectorXcd q = M.adjoint() * y;
        const cd align = lambda * (y.adjoint() * x)(0);
        const cd phase = std::abs(align) > 0.0 ? align / std::abs(align) : cd(1.0);
        for (std::size_t i = 0; i < blocks.size(); ++i)
            delta.block(offsets[i], offsets[i], blocks[i].size, blocks[i].size) =
                phase * unitRankOne(q.segment(offsets[i], blocks[i].size), x.segment(offsets[i], blocks[i].size));
    }
    return best;
}

// Indices of M's rows belonging to the real and to the complex blocks, and the sub-structures.
struct Split {
    std::vector<Index> real, complex;
    BlockStructure complexBlocks;
    std::vector<int> realBlockOf;  // for each real index, which real scalar it repeats
    int realScalars = 0;
};

Split split(const BlockStructure& blocks) {
    Split s;
    const auto offsets = blockOffsets(blocks);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        for (int j = 0; j < blocks[i].size; ++j) {
            if (blocks[i].kind == BlockKind::RepeatedReal) {
                s.real.push_back(offsets[i] + j);
                s.realBlockOf.push_back(s.realScalars);
            } else {
                s.complex.push_back(offsets[i] + j);
            }
        }
        if (blocks[i].kind == BlockKind::RepeatedReal) ++s.realScalars;
        else s.complexBlocks.push_back(blocks[i]);
    }
    return s;
}

MatrixXcd pick(const MatrixXcd& M, const std::vector<Index>& rows, const std::vector<Index>& cols) {
    MatrixXcd out(rows.size(), cols.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < cols.size(); ++j) out(i, j) = M(rows[i], cols[j]);
    return out;
}

// Tracks the best certified perturbation found: Delta in M's ordering with det(I - M Delta) = 0.
class Search {
public:
    Search(const MatrixXcd& M, const BlockStructure& blocks, const MuLowerBoundOptions& options)
        : M_(M), blocks_(blocks), options_(options), s_(split(blocks)) {
        Mrr_ = pick(M, s_.real, s_.real);
        Mrc_ = pick(M, s_.real, s_.complex);
        Mcr_ = pick(M, s_.complex, s_.real);
        Mcc_ = pick(M, s_.complex, s_.complex);
    }

    MuLowerBound run() {
        if (s_.realScalars == 0) {
            tryReals(Eigen::VectorXd());
        } else {
            searchReals();
        }
        return best_;
    }

private:
    // Real values delta (one per real scalar, any size): completes them with the complex blocks
    // solved on the remaining LFT, or (no complex blocks) uses a real eigenvalue of M diag(delta).
    // Returns the level reached (0 when no certificate).
    double tryReals(const Eigen::VectorXd& delta) {
        const Index nr = s_.real.size();
        Eigen::VectorXd d(nr);
        for (Index i = 0; i < nr; ++i) d(i) = delta(s_.realBlockOf[i]);
        const MatrixXcd Dr = d.cast<cd>().asDiagonal();
        MatrixXcd full = MatrixXcd::Zero(M_.rows(), M_.cols());
        if (s_.complex.empty()) {
            // det(I - M Dr / lambda) = 0 needs a real lambda for a real perturbation.
            const Eigen::ComplexEigenSolver<MatrixXcd> eig(Mrr_ * Dr);
            double level = 0.0;
            cd lambda = 0.0;
            for (const cd l : eig.eigenvalues())
                if (std::abs(l.imag()) <= 1e-10 * std::max(1.0, std::abs(l)) && std::abs(l) > level) {
                    level = std::abs(l);
                    lambda = l.real();
                }
            if (level == 0.0) return 0.0;
            place(full, s_.real, Dr / lambda);
            return record(full);
        }
        const MatrixXcd I = MatrixXcd::Identity(nr, nr);
        const Eigen::PartialPivLU<MatrixXcd> lu(I - Mrr_ * Dr);
        if (nr > 0 && std::abs(lu.determinant()) < 1e-13) {
            place(full, s_.real, Dr);  // the reals alone make I - M Delta singular
            return record(full);
        }
        const MatrixXcd F = nr > 0 ? MatrixXcd(Mcc_ + Mcr_ * Dr * lu.solve(Mrc_)) : Mcc_;
        const ComplexCandidate c = complexAscent(F, s_.complexBlocks, options_.ascentIterations);
        if (std::abs(c.eigenvalue) == 0.0) return 0.0;
        place(full, s_.real, Dr);
        place(full, s_.complex, c.delta / c.eigenvalue);
        return record(full);
    }

    void searchReals() {
        const int r = s_.realScalars;
        const double ceiling = maxSingularValue(M_);  // mu never exceeds it
        // Directions: every vertex of the cube when few, plus the coordinate axes.
        std::vector<Eigen::VectorXd> directions;
        if (r <= 6) {
            for (int mask = 0; mask < (1 << r); ++mask) {
                Eigen::VectorXd s(r);
                for (int j = 0; j < r; ++j) s(j) = (mask >> j) & 1 ? -1.0 : 1.0;
                directions.push_back(s);
            }
        }
        for (int j = 0; j < r; ++j)
            for (const double sign : {1.0, -1.0}) {
                Eigen::VectorXd s = Eigen::VectorXd::Zero(r);
                s(j) = sign;
                directions.push_back(s);
            }
        if (s_.complex.empty()) {
            // Scale-free: the level is the real eigenvalue itself; refine the best direction.
            Eigen::VectorXd bestDirection = directions.front();
            double bestLevel = 0.0;
            for (const auto& s : directions) {
                const double level = tryReals(s);
                if (level > bestLevel) { bestLevel = level; bestDirection = s; }
            }
            coordinateRefine(bestDirection, bestLevel);
            return;
        }
        tryReals(Eigen::VectorXd::Zero(r));  // complex blocks alone
        for (const auto& s : directions) {
            // Levels beta above the current best: reals at 1/beta, complex blocks must reach beta.
            const double start = std::max(best_.bound, 1e-12 * ceiling);
            for (int k = options_.levels; k >= 1; --k) {
                const double beta = start * std::pow(ceiling / start, double(k) / options_.levels);
                if (beta <= best_.bound) break;
                if (tryReals(s / beta) >= beta * (1 - 1e-12)) break;
            }
        }
    }

    // Coordinate search over each real scalar's value on a grid in [-1, 1] (pure real case).
    void coordinateRefine(Eigen::VectorXd s, double level) {
        const int points = std::max(3, options_.realGridPoints);
        for (int sweep = 0; sweep < 3; ++sweep) {
            bool improved = false;
            for (Index j = 0; j < s.size(); ++j) {
                for (int k = 0; k < points; ++k) {
                    Eigen::VectorXd trial = s;
                    trial(j) = -1.0 + 2.0 * k / (points - 1);
                    const double l = tryReals(trial);
                    if (l > level * (1 + 1e-12)) { level = l; s = trial; improved = true; }
                }
            }
            if (!improved) break;
        }
    }

    static void place(MatrixXcd& full, const std::vector<Index>& idx, const MatrixXcd& part) {
        for (std::size_t i = 0; i < idx.size(); ++i)
            for (std::size_t j = 0; j < idx.size(); ++j) full(idx[i], idx[j]) = part(i, j);
    }

    double record(const MatrixXcd& delta) {
        const double size = perturbationSize(delta, blocks_);
        if (!(size > 0.0) || !std::isfinite(size)) return 0.0;
        const double level = 1.0 / size;
        if (level > best_.bound) best_ = {level, delta};
        return level;
    }

    const MatrixXcd& M_;
    const BlockStructure& blocks_;
    const MuLowerBoundOptions& options_;
    Split s_;
    MatrixXcd Mrr_, Mrc_, Mcr_, Mcc_;
    MuLowerBound best_;
};

}  // namespace

MuLowerBound muLowerBound(const MatrixXcd& M, const BlockStructure& blocks, const MuLowerBoundOptions& options) {
    const Index size = structureSize(blocks);
    if (M.rows() != size || M.cols() != size)
        throw std::invalid_argument("muLowerBound: M is " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                                    ", the uncertainty structure has size " + std::to_string(size));
    if (!M.allFinite()) throw std::invalid_argument("muLowerBound: M has NaN or infinite entries");
    if (M.isZero(0.0)) return {};
    return Search(M, blocks, options).run();
}

}  // namespace avcosim::robust
