#include "core/robust/hinf_synthesis.hpp"

#include "core/robust/central_controller.hpp"
#include "core/lti/interconnect.hpp"
#include "core/robust/peak_gain.hpp"
#include "core/robust/stability.hpp"
#include "core/robust/state_balancing.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace avcosim::robust {

namespace {

// Rank of m relative to its largest singular value, with SB10FD's threshold sqrt(eps).
Eigen::Index numericalRank(const Eigen::MatrixXd& m) {
    if (m.size() == 0) return 0;
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
    const double threshold = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, s(0));
    return (s.array() > threshold).count();
}

std::vector<std::string> numbered(const std::string& stem, Eigen::Index count) {
    std::vector<std::string> names;
    for (Eigen::Index i = 0; i < count; ++i) names.push_back(stem + std::to_string(i + 1));
    return names;
}

// Inserts `rows` new error outputs (before the measurements) and `cols` new disturbance inputs
// (before the controls) with the given D blocks; the new signals are named when P's are.
lti::StateSpace insertChannels(const lti::StateSpace& P, const PlantPartition& part, Eigen::Index rows,
                               const Eigen::MatrixXd& newErrorsD, Eigen::Index cols, const Eigen::MatrixXd& newInputsD) {
    const Eigen::Index n = P.states(), nz = part.errors, nw = part.disturbances;
    lti::StateSpace R;
    R.A = P.A;
    R.B.setZero(n, P.B.cols() + cols);
    R.B.leftCols(nw) = P.B.leftCols(nw);
    R.B.rightCols(part.controls) = P.B.rightCols(part.controls);
    R.C.setZero(P.C.rows() + rows, n);
    R.C.topRows(nz) = P.C.topRows(nz);
    R.C.bottomRows(part.measurements) = P.C.bottomRows(part.measurements);
    R.D.setZero(R.C.rows(), R.B.cols());
    auto keepColumns = [&](const Eigen::MatrixXd& fromRows, Eigen::Index at, Eigen::Index count, Eigen::Index srcAt) {
        R.D.block(at, 0, count, nw) = fromRows.block(srcAt, 0, count, nw);
        R.D.block(at, nw + cols, count, part.controls) = fromRows.block(srcAt, nw, count, part.controls);
    };
    keepColumns(P.D, 0, nz, 0);
    keepColumns(P.D, nz + rows, part.measurements, nz);
    R.D.middleRows(nz, rows) = newErrorsD;       // rows x all inputs of R
    R.D.middleCols(nw, cols) = newInputsD;       // all outputs of R x cols
    if (!P.inputs.empty()) {
        R.inputs.assign(P.inputs.begin(), P.inputs.begin() + nw);
        for (auto& name : numbered("regularization_noise", cols)) R.inputs.push_back(name);
        R.inputs.insert(R.inputs.end(), P.inputs.end() - part.controls, P.inputs.end());
    }
    if (!P.outputs.empty()) {
        R.outputs.assign(P.outputs.begin(), P.outputs.begin() + nz);
        for (auto& name : numbered("regularization_error", rows)) R.outputs.push_back(name);
        R.outputs.insert(R.outputs.end(), P.outputs.end() - part.measurements, P.outputs.end());
    }
    return R;
}

// Makes D12 full column rank and D21 full row rank when they are not, or explains the failure.
lti::StateSpace regularize(const lti::StateSpace& P, const PlantPartition& part, double epsilon, std::string& note) {
    const Eigen::MatrixXd D12 = P.D.block(0, part.disturbances, part.errors, part.controls);
    const Eigen::MatrixXd D21 = P.D.block(part.errors, 0, part.measurements, part.disturbances);
    const bool d12Deficient = numericalRank(D12) < part.controls;
    const bool d21Deficient = numericalRank(D21) < part.measurements;
    if (!d12Deficient && !d21Deficient) return P;
    if (!(epsilon > 0.0)) {
        throw std::invalid_argument(
            d12Deficient ? "H-infinity synthesis: D12 (controls -> errors) has rank " + std::to_string(numericalRank(D12)) +
                               " < " + std::to_string(part.controls) +
                               " controls: every control must reach an error directly (add a control weight), "
                               "or set HinfOptions::regularization"
                         : "H-infinity synthesis: D21 (disturbances -> measurements) has rank " +
                               std::to_string(numericalRank(D21)) + " < " + std::to_string(part.measurements) +
                               " measurements: every measurement needs its own direct noise, or set "
                               "HinfOptions::regularization");
    }
    const Eigen::Index rows = d12Deficient ? part.controls : 0;
    const Eigen::Index cols = d21Deficient ? part.measurements : 0;
    // New errors epsilon * u; new disturbances epsilon * noise on every measurement.
    Eigen::MatrixXd newErrors = Eigen::MatrixXd::Zero(rows, part.disturbances + cols + part.controls);
    newErrors.rightCols(part.controls).diagonal().setConstant(epsilon);
    Eigen::MatrixXd newInputs = Eigen::MatrixXd::Zero(part.errors + rows + part.measurements, cols);
    if (cols > 0) newInputs.bottomRows(part.measurements).diagonal().setConstant(epsilon);
    note = std::string(d12Deficient ? "D12 rank deficient: errors epsilon*u appended" : "") +
           (d12Deficient && d21Deficient ? "; " : "") +
           (d21Deficient ? "D21 rank deficient: noise inputs epsilon*I on the measurements appended" : "") +
           " (epsilon = " + std::to_string(epsilon) + ")";
    return insertChannels(P, part, rows, newErrors, cols, newInputs);
}

struct Verified {
    lti::StateSpace controller, closedLoop;
    PeakGain byAb13dd;
    double bySweep = 0.0;
};

// Confirms AB13DD's norm of v's closed loop by a frequency sweep (kept in v.bySweep).
bool sweepConfirms(Verified& v, double gamma, double normTolerance) {
    v.bySweep = peakGainBySweep(v.closedLoop).gain;
    return v.bySweep <= gamma * (1.0 + normTolerance);
}

struct Search {
    double lower = 0.0, upper = 0.0;  // not achieved (or 0), achieved
    std::optional<Verified> best;     // the design at upper
};

// Bracket, growing or shrinking by factors of 10 from the initial level, then geometric
// bisection (the level spans decades before convergence) to the relative tolerance. Throws
// std::runtime_error when no level up to maxGamma is achieved.
template <typename Attempt>
Search bisectLevels(const Attempt& attempt, const HinfOptions& options) {
    Search s;
    s.upper = options.initialGamma;
    s.best = attempt(s.upper);
    while (!s.best) {
        s.lower = s.upper;
        s.upper *= 10.0;
        if (s.upper > options.maxGamma)
            throw std::runtime_error("hinfSynthesis: no stabilizing controller achieves gamma <= " +
                                     std::to_string(options.maxGamma));
        s.best = attempt(s.upper);
    }
    while (s.lower == 0.0 && s.upper > options.minGamma) {
        auto smaller = attempt(s.upper / 10.0);
        if (!smaller) {
            s.lower = s.upper / 10.0;
            break;
        }
        s.upper /= 10.0;
        s.best = std::move(smaller);
    }
    while (s.lower > 0.0 && s.upper / s.lower - 1.0 > options.relativeGammaTolerance) {
        const double middle = std::sqrt(s.upper * s.lower);
        if (auto v = attempt(middle)) {
            s.upper = middle;
            s.best = std::move(v);
        } else {
            s.lower = middle;
        }
    }
    return s;
}

}  // namespace

HinfResult hinfSynthesis(const lti::StateSpace& plant, int nMeasurements, int nControls, const HinfOptions& options) {
    if (!(options.relativeGammaTolerance > 0.0) || !(options.initialGamma > 0.0) ||
        !(options.maxGamma > options.minGamma) || !(options.minGamma > 0.0) || !(options.normTolerance >= 0.0))
        throw std::invalid_argument("hinfSynthesis: inconsistent options");
    HinfResult result;
    const lti::StateSpace P = balancedStates(
        regularize(plant, partitionPlant(plant, nMeasurements, nControls), options.regularization, result.regularization));

    // A level is achieved when the central controller exists and its closed loop is stable with
    // a norm within the level by AB13DD and by a frequency sweep. The sweep costs more than the
    // rest of a level together, so a first search confirms by sweep only the level it ends at;
    // where the sweep disagrees with AB13DD there, a second search confirms every level. Either
    // way the level reported is confirmed by both.
    auto attempt = [&](double gamma, bool confirmBySweep) -> std::optional<Verified> {
        ++result.iterations;
        CentralController central = centralController(P, nMeasurements, nControls, gamma);
        if (!central.admissible) return std::nullopt;
        Verified v;
        v.closedLoop = lti::lowerLft(P, central.controller, nMeasurements, nControls);
        if (!v.closedLoop.A.allFinite() || spectralAbscissa(v.closedLoop.A) >= -options.stabilityMargin)
            return std::nullopt;
        v.byAb13dd = hinfNorm(v.closedLoop);
        if (v.byAb13dd.gain > gamma * (1.0 + options.normTolerance)) return std::nullopt;
        if (confirmBySweep && !sweepConfirms(v, gamma, options.normTolerance)) return std::nullopt;
        v.controller = std::move(central.controller);
        return v;
    };
    Search search = bisectLevels([&](double gamma) { return attempt(gamma, false); }, options);
    if (!sweepConfirms(*search.best, search.upper, options.normTolerance))
        search = bisectLevels([&](double gamma) { return attempt(gamma, true); }, options);
    Verified& best = *search.best;
    result.controller = std::move(best.controller);
    result.closedLoop = std::move(best.closedLoop);
    result.gamma = search.upper;
    result.gammaLowerBound = search.lower;
    result.closedLoopNormAb13dd = best.byAb13dd.gain;
    result.closedLoopNormSweep = best.bySweep;
    result.peakFrequency = best.byAb13dd.frequency;
    return result;
}

}  // namespace avcosim::robust
