#include "core/robust/mu_analysis.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust/stability.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::robust {

MuAnalysis muAnalysis(const lti::StateSpace& M, const BlockStructure& blocks, const std::vector<double>& frequencies,
                      bool withLowerBound) {
    requireContinuous(M, "muAnalysis");
    const Eigen::Index size = structureSize(blocks);
    if (M.B.cols() != size || M.C.rows() != size)
        throw std::invalid_argument("muAnalysis: M has " + std::to_string(M.C.rows()) + " outputs and " +
                                    std::to_string(M.B.cols()) + " inputs, the uncertainty has size " +
                                    std::to_string(size));
    if (spectralAbscissa(M.A) >= 0.0)
        throw std::invalid_argument("muAnalysis: M is unstable, so the nominal loop is not stable and mu is meaningless");
    if (frequencies.empty()) throw std::invalid_argument("muAnalysis: no frequencies");
    for (const double omega : frequencies)
        if (!(omega >= 0.0)) throw std::invalid_argument("muAnalysis: negative or NaN frequency");
    const FrequencyResponse response(M);
    MuAnalysis result;
    result.points.resize(frequencies.size());
    // The frequencies are independent; AB13MD keeps no state between calls.
    parallelFor(frequencies.size(), [&](std::size_t i) {
        MuAtFrequency& point = result.points[i];
        point.frequency = frequencies[i];
        const Eigen::MatrixXcd Mw = response.at(point.frequency);
        MuUpperBound upper = muUpperBound(Mw, blocks);
        point.upper = upper.bound;
        point.d = std::move(upper.d);
        point.g = std::move(upper.g);
        if (withLowerBound) {
            MuLowerBound lower = muLowerBound(Mw, blocks);
            point.lower = lower.bound;
            point.perturbation = std::move(lower.perturbation);
        }
    });
    for (const MuAtFrequency& point : result.points) {
        if (point.upper > result.peakUpper) {
            result.peakUpper = point.upper;
            result.peakUpperFrequency = point.frequency;
        }
        if (point.lower > result.peakLower) {
            result.peakLower = point.lower;
            result.peakLowerFrequency = point.frequency;
        }
    }
    return result;
}

}  // namespace avcosim::robust
