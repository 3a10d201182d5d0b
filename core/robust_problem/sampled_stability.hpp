// Robust stability checked by sampling: members of the uncertainty set substituted into a closed
// loop, each judged by the eigenvalues of its A matrix.
#pragma once

#include "core/robust/uncertain_system.hpp"

namespace avcosim::robust_problem {

struct SampledStability {
    int samples = 0;
    int stable = 0;
    double worstSpectralAbscissa = 0.0;  // largest real part of a pole over all samples
};

// closedLoop: an uncertain closed loop (no controls left). Samples as UncertainSystem::sample.
SampledStability sampledStability(const robust::UncertainSystem& closedLoop, unsigned seed, int samples);

}  // namespace avcosim::robust_problem
