#include "core/robust/robust_margins.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/full_scaling_bound.hpp"

#include <algorithm>
#include <numeric>

namespace avcosim::robust {

BlockStructure complexCover(const BlockStructure& blocks) {
    BlockStructure cover;
    for (const auto& b : blocks) {
        if (b.kind == BlockKind::ComplexFull) cover.push_back(b);
        else cover.insert(cover.end(), b.size, {BlockKind::ComplexFull, 1});
    }
    return cover;
}

namespace {
BlockStructure chosen(BlockStructure blocks, RealParameters reals) {
    return reals == RealParameters::AsComplex ? complexCover(blocks) : blocks;
}
}  // namespace

MuAnalysis robustStability(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                           RealParameters reals, bool withLowerBound) {
    return muAnalysis(closedLoop.seenByUncertainty(), chosen(closedLoop.blockStructure(), reals), frequencies,
                      withLowerBound);
}

lti::StateSpace squaredForPerformance(const UncertainSystem& closedLoop) {
    lti::StateSpace N = closedLoop.lft();
    const Eigen::Index w = closedLoop.otherInputs(), z = closedLoop.otherOutputs(), size = std::max(w, z);
    const Eigen::Index inputs = closedLoop.deltaChannels() + size, outputs = closedLoop.deltaChannels() + size;
    N.B.conservativeResizeLike(Eigen::MatrixXd::Zero(N.states(), inputs));
    N.C.conservativeResizeLike(Eigen::MatrixXd::Zero(outputs, N.states()));
    N.D.conservativeResizeLike(Eigen::MatrixXd::Zero(outputs, inputs));
    for (Eigen::Index i = w; i < size; ++i) N.inputs.push_back("performance_padding_in" + std::to_string(i - w + 1));
    for (Eigen::Index i = z; i < size; ++i) N.outputs.push_back("performance_padding_out" + std::to_string(i - z + 1));
    return N;
}

MuAnalysis robustPerformance(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                             RealParameters reals, bool withLowerBound) {
    return muAnalysis(squaredForPerformance(closedLoop), chosen(closedLoop.blockStructure(true), reals), frequencies,
                      withLowerBound);
}

MuPeak robustStabilityPeak(const UncertainSystem& closedLoop, const MuAnalysis& grid, RealParameters reals) {
    return muPeak(closedLoop.seenByUncertainty(), chosen(closedLoop.blockStructure(), reals), grid);
}

MuPeak robustPerformancePeak(const UncertainSystem& closedLoop, const MuAnalysis& grid, RealParameters reals) {
    return muPeak(squaredForPerformance(closedLoop), chosen(closedLoop.blockStructure(true), reals), grid);
}

namespace {

FullScalingPeak fullScalingPeak(const lti::StateSpace& M, const BlockStructure& blocks, const MuAnalysis& diagonal,
                                RealParameters reals) {
    const FrequencyResponse response(M);
    const auto& points = diagonal.points;
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a].upper > points[b].upper; });
    FullScalingPeak peak;
    for (const std::size_t i : order) {
        const MuAtFrequency& p = points[i];
        if (p.upper <= peak.upper) break;
        // The lower bound is one of the repeated structure only when the reals stay real.
        const double floor = reals == RealParameters::AsReal ? std::min(p.lower, p.upper) : 0.0;
        const double bound = fullScalingBound(response.at(p.frequency), blocks, p.upper, floor,
                                              reals == RealParameters::AsComplex).bound;
        ++peak.frequenciesRefined;
        if (bound > peak.upper) peak = {bound, p.frequency, peak.frequenciesRefined};
    }
    return peak;
}

}  // namespace

FullScalingPeak robustStabilityFullScalings(const UncertainSystem& closedLoop, const MuAnalysis& diagonal,
                                            RealParameters reals) {
    return fullScalingPeak(closedLoop.seenByUncertainty(), closedLoop.blockStructure(), diagonal, reals);
}

FullScalingPeak robustPerformanceFullScalings(const UncertainSystem& closedLoop, const MuAnalysis& diagonal,
                                              RealParameters reals) {
    return fullScalingPeak(squaredForPerformance(closedLoop), closedLoop.blockStructure(true), diagonal, reals);
}

}  // namespace avcosim::robust
