#include "core/robust/worst_case.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust/perturbation_realization.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The squared closed loop at one frequency, split for the skewed problem: the performance rows
// are divided by the gain level gamma, so that mu(N_gamma) < 1 iff every Delta of the set keeps
// the gain below gamma (main loop theorem).
class SkewedProblem {
public:
    SkewedProblem(MatrixXcd N, Index deltaChannels, BlockStructure blocks)
        : N_(std::move(N)), d_(deltaChannels), blocks_(std::move(blocks)), uncertainty_(blocks_.begin(), blocks_.end() - 1) {}

    MatrixXcd at(double gamma) const {
        MatrixXcd scaled = N_;
        scaled.bottomRows(N_.rows() - d_) /= gamma;
        return scaled;
    }
    const BlockStructure& blocks() const { return blocks_; }
    MatrixXcd uncertaintyPart() const { return N_.topLeftCorner(d_, d_); }
    const BlockStructure& uncertaintyBlocks() const { return uncertainty_; }
    double nominalGain() const { return maxSingularValue(N_.bottomRightCorner(N_.rows() - d_, N_.cols() - d_)); }
    // sigma_max of Fu(N, delta) for a structured delta of the Delta channels; infinite when
    // I - N11 delta is singular.
    double gainWith(const MatrixXcd& delta) const {
        const MatrixXcd I = MatrixXcd::Identity(d_, d_);
        const Eigen::PartialPivLU<MatrixXcd> lu(I - N_.topLeftCorner(d_, d_) * delta);
        if (!(std::abs(lu.determinant()) > 1e-14)) return kInfinity;
        const MatrixXcd Fu = N_.bottomRightCorner(N_.rows() - d_, N_.cols() - d_) +
                             N_.bottomLeftCorner(N_.rows() - d_, d_) * delta * lu.solve(N_.topRightCorner(d_, N_.cols() - d_));
        return maxSingularValue(Fu);
    }

private:
    MatrixXcd N_;
    Index d_;
    BlockStructure blocks_, uncertainty_;
};

bool robustlyStableHere(const SkewedProblem& p) {
    return muUpperBound(p.uncertaintyPart(), p.uncertaintyBlocks()).bound < 1.0;
}

// Smallest level proven by the upper bound (infinity when none up to maxGain).
double upperGain(const SkewedProblem& p, const WorstCaseOptions& o) {
    if (!robustlyStableHere(p)) return kInfinity;
    auto proven = [&](double gamma) { return muUpperBound(p.at(gamma), p.blocks()).bound < 1.0; };
    double lower = std::max(p.nominalGain(), 1e-12), upper = 2.0 * lower;
    while (!proven(upper)) {
        lower = upper;
        upper *= 4.0;
        if (upper > o.maxGain) return kInfinity;
    }
    while (upper / lower - 1.0 > o.relativeTolerance) {
        const double middle = std::sqrt(upper * lower);
        (proven(middle) ? upper : lower) = middle;
    }
    return upper;
}

struct Certified {
    double gain = 0.0;
    MatrixXcd delta;  // normalised, Delta channels only
};

// Largest gain attained by a certified perturbation of the set, by bisection on the level with
// the lower bound of the skewed problem; a lower bound >= 1 of the whole loop at level 0 means a
// perturbation of the set puts a pole on the axis here.
Certified lowerGain(const SkewedProblem& p, Index deltaChannels, double ceiling, const WorstCaseOptions& o) {
    Certified best{p.nominalGain(), MatrixXcd::Zero(deltaChannels, deltaChannels)};
    const MuLowerBound stability = muLowerBound(p.uncertaintyPart(), p.uncertaintyBlocks());
    if (stability.bound >= 1.0) return {kInfinity, stability.perturbation};
    double lower = std::max(best.gain, 1e-12);
    double upper = std::isfinite(ceiling) ? ceiling : o.maxGain;
    auto attempt = [&](double gamma) {
        const MuLowerBound lb = muLowerBound(p.at(gamma), p.blocks());
        if (lb.bound < 1.0) return false;
        MatrixXcd delta = lb.perturbation.topLeftCorner(deltaChannels, deltaChannels);
        const double gain = p.gainWith(delta);
        if (gain > best.gain) best = {gain, std::move(delta)};
        return true;
    };
    attempt(upper);
    while (upper / lower - 1.0 > o.relativeTolerance) {
        const double middle = std::sqrt(upper * lower);
        if (attempt(middle)) lower = std::max(middle, best.gain);
        else upper = middle;
        if (best.gain >= upper) break;
    }
    return best;
}

// Indices of the highest local maxima of `values` (ties and plateaus counted once), at most `count`.
std::vector<std::size_t> highestPeaks(const std::vector<double>& values, int count) {
    std::vector<std::size_t> peaks;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const bool left = i == 0 || values[i] >= values[i - 1];
        const bool right = i + 1 == values.size() || values[i] > values[i + 1];
        if (left && right) peaks.push_back(i);
    }
    std::sort(peaks.begin(), peaks.end(), [&](std::size_t a, std::size_t b) { return values[a] > values[b]; });
    if (peaks.size() > static_cast<std::size_t>(std::max(1, count))) peaks.resize(std::max(1, count));
    return peaks;
}

}  // namespace

WorstCase worstCaseGain(const UncertainSystem& closedLoop, const std::vector<double>& frequencies,
                        const WorstCaseOptions& options) {
    if (frequencies.empty()) throw std::invalid_argument("worstCaseGain: no frequencies");
    if (!(options.relativeTolerance > 0.0) || !(options.maxGain > 0.0))
        throw std::invalid_argument("worstCaseGain: inconsistent options");
    for (const double w : frequencies)
        if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument("worstCaseGain: negative or non-finite frequency");
    const lti::StateSpace squared = squaredForPerformance(closedLoop);
    if (spectralAbscissa(squared.A) >= 0.0)
        throw std::invalid_argument("worstCaseGain: the nominal closed loop is unstable");
    const FrequencyResponse response(squared);
    const BlockStructure blocks = closedLoop.blockStructure(true);
    const Index d = closedLoop.deltaChannels();
    auto problemAt = [&](double w) { return SkewedProblem(response.at(w), d, blocks); };

    WorstCase result;
    result.frequencies = frequencies;
    result.upperBounds.resize(frequencies.size());
    std::vector<double> ranking(frequencies.size());
    parallelFor(frequencies.size(), [&](std::size_t i) {
        const SkewedProblem p = problemAt(frequencies[i]);
        result.upperBounds[i] = upperGain(p, options);
        // Where the bound is infinite, rank by how far robust stability fails.
        ranking[i] = std::isfinite(result.upperBounds[i])
                         ? result.upperBounds[i]
                         : options.maxGain * (1.0 + muUpperBound(p.uncertaintyPart(), p.uncertaintyBlocks()).bound);
    });
    for (const double bound : result.upperBounds) result.gainUpperBound = std::max(result.gainUpperBound, bound);
    const std::vector<std::size_t> candidates = highestPeaks(ranking, options.candidateFrequencies);
    std::vector<Certified> certified(candidates.size());
    parallelFor(candidates.size(), [&](std::size_t c) {
        const std::size_t i = candidates[c];
        certified[c] = lowerGain(problemAt(frequencies[i]), d, result.upperBounds[i], options);
    });
    Certified best{-1.0, {}};
    for (std::size_t c = 0; c < candidates.size(); ++c)
        if (certified[c].gain > best.gain) {
            best = std::move(certified[c]);
            result.frequency = frequencies[candidates[c]];
        }
    result.predictedGain = best.gain;
    result.normalizedDelta = best.delta;
    result.destabilizing = !std::isfinite(best.gain);
    result.perturbation = realizePerturbation(closedLoop, best.delta, result.frequency);
    result.closedLoop = closedLoop.substitute(result.perturbation);
    try {
        result.realizedGain = FrequencyResponse(result.closedLoop).maxSingularValue(result.frequency);
    } catch (const std::domain_error&) {
        result.realizedGain = kInfinity;  // the perturbation put a closed-loop pole at j omega
    }
    return result;
}

}  // namespace avcosim::robust
