#include "mu_analysis.hpp"

#include "frequency_response.hpp"
#include "mu_lower_bound.hpp"
#include "mu_upper_bound.hpp"
#include "stability.hpp"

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
    const FrequencyResponse response(M);
    MuAnalysis result;
    for (const double omega : frequencies) {
        if (!(omega >= 0.0)) throw std::invalid_argument("muAnalysis: negative or NaN frequency");
        const Eigen::MatrixXcd Mw = response.at(omega);
        MuAtFrequency point;
        point.frequency = omega;
        MuUpperBound upper = muUpperBound(Mw, blocks);
        point.upper = upper.bound;
        point.d = std::move(upper.d);
        point.g = std::move(upper.g);
        if (withLowerBound) {
            MuLowerBound lower = muLowerBound(Mw, blocks);
            point.lower = lower.bound;
            point.perturbation = std::move(lower.perturbation);
        }
        if (point.upper > result.peakUpper) {
            result.peakUpper = point.upper;
            result.peakUpperFrequency = omega;
        }
        if (point.lower > result.peakLower) {
            result.peakLower = point.lower;
            result.peakLowerFrequency = omega;
        }
        result.points.push_back(std::move(point));
    }
    return result;
}

}  // namespace avcosim::robust
