#include "core/robust/mu_upper_bound.hpp"

#include "core/robust/slicot.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>
#include <vector>

namespace avcosim::robust {

MuUpperBound muUpperBound(const Eigen::MatrixXcd& M, const BlockStructure& blocks) {
    using namespace slicot;
    const Eigen::Index size = structureSize(blocks);
    if (M.rows() != size || M.cols() != size)
        throw std::invalid_argument("muUpperBound: M is " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                                    ", the uncertainty structure has size " + std::to_string(size));
    if (!M.allFinite()) throw std::invalid_argument("muUpperBound: M has NaN or infinite entries");
    MuUpperBound result;
    if (size == 1 && blocks.front().kind == BlockKind::RepeatedReal) {
        // AB13MD answers 0 for a lone 1x1 real block whatever M is; the exact value is |m| for
        // a real m and 0 otherwise (no real delta cancels a complex number).
        result.bound = M(0, 0).imag() == 0.0 ? std::abs(M(0, 0)) : 0.0;
        result.d = Eigen::VectorXd::Ones(1);
        result.g = Eigen::VectorXd::Zero(1);
        return result;
    }
    std::vector<Int> nblock, itype;
    for (const auto& b : blocks) {
        if (b.kind == BlockKind::ComplexFull) {
            nblock.push_back(b.size);
            itype.push_back(2);
        } else {
            nblock.insert(nblock.end(), b.size, 1);
            itype.insert(itype.end(), b.size, 1);
        }
    }
    const Int n = static_cast<Int>(size), m = static_cast<Int>(nblock.size()), ldz = leading(n);
    Eigen::MatrixXcd z = M;
    const Int realCount = static_cast<Int>(std::count(itype.begin(), itype.end(), 1));
    std::vector<double> x(std::max<Int>(1, m + realCount - 1));
    result.d.resize(n);
    result.g.resize(n);
    // Documented workspace with a generous block-size term for performance.
    const Int ldwork = 2 * n * n * m - n * n + 9 * m * m + n * m + 11 * n + 33 * m - 11 + 64 * n;
    const Int lzwork = 6 * n * n * m + 12 * n * n + 6 * m + 6 * n - 3 + 64 * n;
    std::vector<Int> iwork(std::max<Int>(4 * m - 2, n));
    std::vector<double> dwork(std::max<Int>(1, ldwork));
    std::vector<std::complex<double>> zwork(std::max<Int>(1, lzwork));
    Int info = 0;
    ab13md_("N", &n, z.data(), &ldz, &m, nblock.data(), itype.data(), x.data(), &result.bound, result.d.data(),
            result.g.data(), iwork.data(), dwork.data(), &ldwork, zwork.data(), &lzwork, &info, 1);
    checkInfo("AB13MD", info,
              {{1, "the block sizes must be positive"},
               {2, "the block sizes do not add up to the size of M"},
               {3, "a real block is larger than 1x1"},
               {4, "a block type is neither real nor complex"},
               {5, "solving linear equations or inverting a matrix failed"},
               {6, "computing eigenvalues or singular values failed"}});
    if (!std::isfinite(result.bound)) throw std::runtime_error("muUpperBound: AB13MD returned a non-finite bound");
    return result;
}

}  // namespace avcosim::robust
