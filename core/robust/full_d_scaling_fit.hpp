// Full D-scalings on repeated scalar blocks for the D-step of D-K iteration. A repeated scalar
// delta * I_r commutes with any r x r D, so its block can be scaled by a full D, where a diagonal
// D treats its r copies as independent scalars (a larger set, with a higher bound). Pointwise, the
// optimal full D jumps between neighbouring frequencies near lightly damped resonances (it is far
// from unique where the block hardly matters), so no fit follows it. Instead each block of an
// already diagonally scaled N gets a mixing
//     T_b(s) = D0 + sum_p C_p / (s + p)     (D0, C_p real r x r; the poles p given)
// chosen to minimise the peak over the grid of sigma_max(T N T^-1), T = diag(T_b, I): smooth by
// construction, stable, and kept minimum phase so that T_b^-1 can scale a plant too.
#pragma once

#include "core/lti/state_space.hpp"

#include <utility>
#include <vector>

namespace avcosim::robust {

struct FullDScaling {
    std::vector<lti::StateSpace> factors;   // T_b per block: r x r, stable
    std::vector<lti::StateSpace> inverses;  // T_b^-1: stable
    double peakBefore = 0.0;  // max over the grid of sigma_max(N)
    double peak = 0.0;        // the same with the mixings
};

// N: square matrices, one per frequency (rad/s, > 0); blocks: (first row, size) of each repeated
// block in N; poles: > 0 (none: constant mixings). Throws std::invalid_argument for mismatched or
// empty data, blocks outside N or overlapping, non-positive poles or frequencies.
FullDScaling fitFullDScaling(const std::vector<Eigen::MatrixXcd>& N, const std::vector<double>& frequencies,
                             const std::vector<std::pair<Eigen::Index, Eigen::Index>>& blocks,
                             const std::vector<double>& poles);

}  // namespace avcosim::robust
