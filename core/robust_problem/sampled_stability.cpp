#include "core/robust_problem/sampled_stability.hpp"

#include "core/robust/stability.hpp"

#include <algorithm>
#include <limits>

namespace avcosim::robust_problem {

SampledStability sampledStability(const robust::UncertainSystem& closedLoop, unsigned seed, int samples) {
    SampledStability result;
    result.worstSpectralAbscissa = -std::numeric_limits<double>::infinity();
    for (const lti::StateSpace& member : closedLoop.sample(seed, samples)) {
        const double abscissa = robust::spectralAbscissa(member.A);
        result.worstSpectralAbscissa = std::max(result.worstSpectralAbscissa, abscissa);
        ++result.samples;
        if (abscissa < 0.0) ++result.stable;
    }
    return result;
}

}  // namespace avcosim::robust_problem
