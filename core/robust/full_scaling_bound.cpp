#include "core/robust/full_scaling_bound.hpp"

extern "C" {
#include <dsdp/dsdp5.h>
}

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <vector>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

// The scalings as a linear combination of Hermitian basis matrices.
struct Scaling {
    MatrixXcd basis;
    bool isG = false;  // a G term (else a D term)
};

std::vector<Scaling> scalingBasis(const BlockStructure& blocks, Index n, bool realsAsComplex) {
    std::vector<Scaling> basis;
    const std::vector<Index> offsets = blockOffsets(blocks);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const Index o = offsets[b], r = blocks[b].size;
        if (blocks[b].kind == BlockKind::ComplexFull) {
            MatrixXcd E = MatrixXcd::Zero(n, n);
            E.block(o, o, r, r).setIdentity();
            basis.push_back({E, false});
            continue;
        }
        // A repeated scalar: D (and G for a real one) any Hermitian r x r matrix.
        for (const bool isG : {false, true}) {
            if (isG && realsAsComplex) continue;
            for (Index i = 0; i < r; ++i)
                for (Index j = i; j < r; ++j) {
                    MatrixXcd E = MatrixXcd::Zero(n, n);
                    E(o + i, o + j) = E(o + j, o + i) = 1.0;
                    basis.push_back({E, isG});
                    if (i == j) continue;
                    E.setZero();
                    E(o + i, o + j) = cd(0.0, 1.0);
                    E(o + j, o + i) = cd(0.0, -1.0);
                    basis.push_back({E, isG});
                }
        }
    }
    return basis;
}

// Real symmetric embedding of a Hermitian matrix, packed (lower triangle by rows) as DSDP takes it.
std::vector<double> packedEmbedding(const MatrixXcd& H, double scale) {
    const Index n = H.rows(), m = 2 * n;
    MatrixXd S(m, m);
    S << H.real(), -H.imag(), H.imag(), H.real();
    std::vector<double> packed;
    packed.reserve(static_cast<std::size_t>(m * (m + 1) / 2));
    for (Index i = 0; i < m; ++i)
        for (Index j = 0; j <= i; ++j) packed.push_back(scale * 0.5 * (S(i, j) + S(j, i)));
    return packed;
}

MatrixXcd lmiTerm(const Scaling& s, const MatrixXcd& M, double level) {
    if (s.isG) return cd(0.0, 1.0) * (s.basis * M - M.adjoint() * s.basis);
    return M.adjoint() * s.basis * M - level * s.basis;
}

struct Certificate {
    MatrixXcd d, g;
};

// Whether D and G prove M^H D M + j (G M - M^H G) - level D < 0 with D > 0, with a margin above
// the rounding error of forming and decomposing these matrices.
bool certifies(const MatrixXcd& M, const MatrixXcd& D, const MatrixXcd& G, double level) {
    const double eps = std::numeric_limits<double>::epsilon() * 1e3 * static_cast<double>(M.rows());
    const double normM = M.norm(), normD = D.norm(), normG = G.norm();
    const Eigen::SelfAdjointEigenSolver<MatrixXcd> dEig(0.5 * (D + D.adjoint()), Eigen::EigenvaluesOnly);
    if (dEig.info() != Eigen::Success || !(dEig.eigenvalues().minCoeff() > eps * normD)) return false;
    const MatrixXcd F = M.adjoint() * D * M + cd(0.0, 1.0) * (G * M - M.adjoint() * G) - level * D;
    const Eigen::SelfAdjointEigenSolver<MatrixXcd> fEig(0.5 * (F + F.adjoint()), Eigen::EigenvaluesOnly);
    const double rounding = eps * (normM * normM * normD + 2.0 * normG * normM + level * normD);
    return fEig.info() == Eigen::Success && fEig.eigenvalues().maxCoeff() < -rounding;
}

struct SolverDeleter {
    void operator()(DSDP solver) const { DSDPDestroy(solver); }
};
using Solver = std::unique_ptr<std::remove_pointer_t<DSDP>, SolverDeleter>;

// Solves: maximise s subject to -(M^H D M + j(GM - M^H G) - level D) - s I >= 0, D - I >= 0, the
// variables boxed; returns the scalings when they certify the level.
bool tryLevel(const MatrixXcd& M, const std::vector<Scaling>& basis, double level, Certificate& out) {
    const Index n = M.rows();
    const int vars = static_cast<int>(basis.size()) + 1, size = static_cast<int>(2 * n);
    // DSDP keeps pointers to the data until it is destroyed: declared before the solver.
    std::vector<std::vector<double>> data;
    DSDP raw = nullptr;
    if (DSDPCreate(vars, &raw) != 0) return false;
    const Solver owner(raw);
    DSDP solver = owner.get();
    SDPCone cone = nullptr;
    bool ok = DSDPCreateSDPCone(solver, 2, &cone) == 0 && SDPConeSetBlockSize(cone, 0, size) == 0 &&
              SDPConeSetBlockSize(cone, 1, size) == 0;
    for (int p = 0; ok && p + 1 < vars; ++p) {
        const Scaling& s = basis[static_cast<std::size_t>(p)];
        data.push_back(packedEmbedding(lmiTerm(s, M, level), 1.0));
        ok = SDPConeSetADenseVecMat(cone, 0, p + 1, size, 1.0, data.back().data(), static_cast<int>(data.back().size())) == 0;
        if (ok && !s.isG) {
            data.push_back(packedEmbedding(s.basis, -1.0));
            ok = SDPConeSetADenseVecMat(cone, 1, p + 1, size, 1.0, data.back().data(), static_cast<int>(data.back().size())) == 0;
        }
        ok = ok && DSDPSetDualObjective(solver, p + 1, 0.0) == 0;
    }
    ok = ok && SDPConeSetIdentity(cone, 0, vars, size, 1.0) == 0 && SDPConeSetIdentity(cone, 1, 0, size, -1.0) == 0 &&
         DSDPSetDualObjective(solver, vars, 1.0) == 0 && DSDPSetYBounds(solver, -1e6, 1e6) == 0 &&
         DSDPSetGapTolerance(solver, 1e-7) == 0 && DSDPSetup(solver) == 0 && DSDPSolve(solver) == 0;
    std::vector<double> y(static_cast<std::size_t>(vars), 0.0);
    if (!ok || DSDPGetY(solver, y.data(), vars) != 0) return false;
    MatrixXcd D = MatrixXcd::Zero(n, n), G = MatrixXcd::Zero(n, n);
    for (std::size_t p = 0; p < basis.size(); ++p) (basis[p].isG ? G : D) += y[p] * basis[p].basis;
    if (!certifies(M, D, G, level)) return false;
    out = {D, G};
    return true;
}

}  // namespace

FullScalingBound fullScalingBound(const MatrixXcd& M, const BlockStructure& blocks, double ceiling, double floor,
                                  bool realsAsComplex, double relativeTolerance) {
    const Index n = structureSize(blocks);
    if (M.rows() != n || M.cols() != n)
        throw std::invalid_argument("fullScalingBound: M is " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                                    ", the uncertainty structure has size " + std::to_string(n));
    if (!M.allFinite()) throw std::invalid_argument("fullScalingBound: M has NaN or infinite entries");
    if (!(floor >= 0.0) || !(ceiling >= floor) || !std::isfinite(ceiling) || !(relativeTolerance > 0.0))
        throw std::invalid_argument("fullScalingBound: inconsistent bracket or tolerance");
    const std::vector<Scaling> basis = scalingBasis(blocks, n, realsAsComplex);
    FullScalingBound result;
    result.bound = ceiling;
    double low = floor, high = ceiling;
    // A lower bound of 0 would never end a relative bisection: stop at 1e-6 of the ceiling.
    while (high - low > relativeTolerance * high && high > 1e-6 * ceiling) {
        const double middle = 0.5 * (low + high);
        Certificate c;
        ++result.programs;
        if (tryLevel(M, basis, middle * middle, c)) {
            high = result.bound = middle;
            result.d = std::move(c.d);
            result.g = std::move(c.g);
        } else {
            low = middle;
        }
    }
    return result;
}

}  // namespace avcosim::robust
