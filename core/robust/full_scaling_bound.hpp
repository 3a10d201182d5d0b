// Upper bound of mu with full scalings on the repeated real scalars: for a block k*I_r the D-G
// bound of Fan, Tits and Doyle allows a full Hermitian r x r D and G, where AB13MD (real blocks of
// size 1 only) takes r independent scalars with diagonal D and G. The study's parameters k and b
// enter three times each, and there the diagonal bound can be far above mu.
//
// The bound is the smallest beta for which scalings D > 0, G (Hermitian, commuting with Delta,
// zero on the complex blocks) give
//     M^H D M + j (G M - M^H G) - beta^2 D < 0,
// found by bisection on beta with one semidefinite program (DSDP) per level. Every level accepted
// is certified here: the D and G the solver returns are checked by an eigenvalue decomposition.
#pragma once

#include "core/robust/block_structure.hpp"

namespace avcosim::robust {

struct FullScalingBound {
    double bound = 0.0;         // the certified level (the ceiling when none below it was certified)
    Eigen::MatrixXcd d, g;      // scalings that certify it (empty when the ceiling was kept)
    int programs = 0;           // semidefinite programs solved
};

// ceiling: a level known to hold (e.g. AB13MD's bound); floor: one known not to (a lower bound
// of mu, or 0). The bisection stops when the bracket is within relativeTolerance. With
// realsAsComplex the repeated real blocks count as repeated complex scalars (G = 0, D full).
// Throws std::invalid_argument for a non-square M of the wrong size, non-finite entries or an
// inconsistent bracket. Not safe to call from several threads at once (DSDP keeps global state).
FullScalingBound fullScalingBound(const Eigen::MatrixXcd& M, const BlockStructure& blocks, double ceiling,
                                  double floor = 0.0, bool realsAsComplex = false, double relativeTolerance = 1e-3);

}  // namespace avcosim::robust
