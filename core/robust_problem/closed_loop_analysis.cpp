#include "robust_problem/closed_loop_analysis.hpp"

#include "lti/frequency_response.hpp"
#include "lti/interconnect.hpp"
#include "lti/stability.hpp"
#include "robust_problem/generalized_plant.hpp"

#include <algorithm>
#include <stdexcept>

namespace avcosim::robust_problem {

namespace {

// Poles with damping ratio below this get their natural frequency added to the grid.
constexpr double kLightDamping = 0.3;

std::vector<std::string> headNames(const std::vector<std::string>& names, Eigen::Index count) {
    return {names.begin(), names.begin() + count};
}

robust::MuAnalysis analyse(const lti::StateSpace& M, const robust::BlockStructure& blocks,
                           const std::vector<double>& frequencies, bool withLowerBound) {
    if (!lti::isStable(M))
        throw std::invalid_argument("mu analysis: the nominal closed loop is unstable, so robust stability fails at delta = 0");
    return robust::muAnalysis(M, blocks, frequencies, withLowerBound);
}

}  // namespace

lti::StateSpace uncertaintyLoop(const UncertainPlant& plant, const lti::StateSpace& K) {
    return lti::lowerLft(plant.lft, K, kMeasurements, kControls);
}

robust::MuAnalysis robustStability(const UncertainPlant& plant, const lti::StateSpace& K,
                                   const robust::BlockStructure& blocks, const std::vector<double>& frequencies,
                                   bool withLowerBound) {
    const lti::StateSpace loop = uncertaintyLoop(plant, K);
    const Eigen::Index r = plant.uncertaintyChannels();
    const lti::StateSpace M = lti::selectSignals(loop, headNames(loop.outputs, r), headNames(loop.inputs, r));
    return analyse(M, blocks, frequencies, withLowerBound);
}

robust::MuAnalysis robustPerformance(const UncertainPlant& plant, const lti::StateSpace& K,
                                     const robust::BlockStructure& blocks, const std::vector<double>& frequencies,
                                     bool withLowerBound) {
    const lti::StateSpace M = uncertaintyLoop(plant, K);
    const Eigen::Index r = plant.uncertaintyChannels();
    const Eigen::Index disturbances = M.inputCount() - r, errors = M.outputCount() - r;
    if (disturbances != errors)
        throw std::invalid_argument("robust performance: " + std::to_string(errors) + " errors and " +
                                    std::to_string(disturbances) + " disturbances; the performance block must be square");
    robust::BlockStructure withPerformance = blocks;
    withPerformance.push_back({robust::BlockKind::ComplexFull, static_cast<int>(errors)});
    return analyse(M, withPerformance, frequencies, withLowerBound);
}

std::vector<double> analysisGrid(const lti::StateSpace& loop, int points) {
    std::vector<double> grid = lti::logspace(-2.0, 3.0, points);
    const Eigen::VectorXcd p = lti::poles(loop);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        const double wn = std::abs(p(i));
        if (p(i).imag() > 0.0 && -p(i).real() < kLightDamping * wn && wn > 1e-2 && wn < 1e3) {
            grid.push_back(wn);
            grid.push_back(p(i).imag());  // the damped frequency, where the resonance peaks
        }
    }
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

}  // namespace avcosim::robust_problem
