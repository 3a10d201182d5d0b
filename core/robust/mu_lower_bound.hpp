// Lower bound of the structured singular value mu, always certified by an actual structured
// perturbation Delta with det(I - M Delta) = 0, so that mu >= 1 / size(Delta).
#pragma once

#include "core/robust/block_structure.hpp"

namespace avcosim::robust {

struct MuLowerBound {
    double bound = 0.0;  // 1 / perturbationSize(perturbation); 0 when none was found
    // Structured Delta (complex full blocks, real repeated scalars) making I - M Delta singular;
    // empty when bound is 0.
    Eigen::MatrixXcd perturbation;
};

struct MuLowerBoundOptions {
    int ascentIterations = 40;   // power-type iterations on the complex blocks
    int levels = 30;             // levels tried between the complex-only bound and sigma_max(M)
    int realGridPoints = 21;     // values per real scalar in the coordinate search
};

// Complex blocks: a power-type iteration on the dominant eigenvalue of M Delta (rank-one unit
// blocks aligned with its left and right eigenvectors). Real scalars: a search over their values
// (vertices, then a coordinate grid), the complex blocks being solved for each choice of the
// reals on the remaining LFT. Every candidate is evaluated exactly; the best is returned.
MuLowerBound muLowerBound(const Eigen::MatrixXcd& M, const BlockStructure& blocks, const MuLowerBoundOptions& options = {});

}  // namespace avcosim::robust
