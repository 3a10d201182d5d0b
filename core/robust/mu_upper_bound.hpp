// Upper bound of the structured singular value mu of a complex matrix (SLICOT AB13MD, the
// D-G scaling bound of Fan, Tits and Doyle).
#pragma once

#include "core/robust/block_structure.hpp"

namespace avcosim::robust {

struct MuUpperBound {
    double bound = 0.0;
    // Diagonal scalings, one entry per row of M, such that
    // M^H D^2 M + j (G M - M^H G) - bound^2 D^2 <= 0 (G is zero for purely complex structures).
    Eigen::VectorXd d, g;
};

// AB13MD accepts real blocks of size 1 only, so a real scalar repeated r times is bounded as r
// independent real scalars: the bound stays valid (the independent set contains the repeated
// one) but may be conservative. Throws std::invalid_argument when M is not square of the
// structure's size or has non-finite entries, and SlicotError when AB13MD fails.
MuUpperBound muUpperBound(const Eigen::MatrixXcd& M, const BlockStructure& blocks);

}  // namespace avcosim::robust
