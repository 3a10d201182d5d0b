#include "robust_margins.hpp"

#include <algorithm>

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

}  // namespace avcosim::robust
