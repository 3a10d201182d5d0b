#include "core/robust/dk_iteration.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/dg_scaling_fit.hpp"
#include "core/robust/full_d_scaling_fit.hpp"
#include "core/robust/g_scaling_transform.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/loop_closure.hpp"
#include "core/robust/magnitude_fit.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust/stability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Clock = std::chrono::steady_clock;

// Inverse of a biproper SISO system (its D is invertible).
lti::StateSpace inverse(const lti::StateSpace& d) {
    const double dInv = 1.0 / d.D(0, 0);
    lti::StateSpace inv;
    inv.A = d.A - d.B * dInv * d.C;
    inv.B = d.B * dInv;
    inv.C = -dInv * d.C;
    inv.D = Eigen::MatrixXd::Constant(1, 1, dInv);
    return inv;
}

// diag(scales..., I_rest) as one system.
lti::StateSpace diagonalScaling(const std::vector<lti::StateSpace>& scales, Index rest) {
    std::vector<lti::StateSpace> blocks = scales;
    if (rest > 0) blocks.push_back(lti::staticGain(Eigen::MatrixXd::Identity(rest, rest)));
    lti::StateSpace s = lti::append(blocks);
    s.inputs.clear();
    s.outputs.clear();
    return s;
}

// A real parameter entering more than once: its block can take a full D.
bool isRepeated(const UncertaintyBlock& block) { return block.kind == BlockKind::RepeatedReal && block.size > 1; }

// Which rows of Delta belong to real parameters.
std::vector<bool> realRows(const BlockStructure& blocks) {
    std::vector<bool> rows;
    for (const auto& b : blocks) rows.insert(rows.end(), b.size, b.kind == BlockKind::RepeatedReal);
    return rows;
}

// Beyond the grid the D-scales are unknown; the fit holds them at their end values over this many
// decades on either side, so that no fitted corner or resonance outside the grid scales the plant
// where nothing constrains it (the K-step's norm counts every frequency, not only the grid's).
constexpr double kHeldDecades = 2.0;
constexpr int kHeldPointsPerDecade = 10;
constexpr double kHeldWeight = 0.1;
// Weight of a grid point in the D fit: (mu / peak mu) to this power.
constexpr double kWeightExponent = 2.0;

struct FitGrid {
    std::vector<double> frequencies;
    std::size_t below = 0, above = 0;  // held points before and after the grid's own
};

FitGrid fitGrid(const std::vector<double>& grid) {
    const auto [lo, hi] = std::minmax_element(grid.begin(), grid.end());
    FitGrid fit;
    const int held = static_cast<int>(kHeldDecades * kHeldPointsPerDecade);
    if (*lo > 0.0)
        for (int i = held; i >= 1; --i) fit.frequencies.push_back(*lo * std::pow(10.0, -double(i) / kHeldPointsPerDecade));
    fit.below = fit.frequencies.size();
    fit.frequencies.insert(fit.frequencies.end(), grid.begin(), grid.end());
    for (int i = 1; i <= held; ++i) fit.frequencies.push_back(*hi * std::pow(10.0, double(i) / kHeldPointsPerDecade));
    fit.above = static_cast<std::size_t>(held);
    return fit;
}

// What one K-step gives: the controller and its unscaled closed loop, analysed.
struct Step {
    lti::StateSpace controller;
    double gamma = 0.0;
    MuAnalysis complexMu;
    MuAnalysis mixed;
    double mixedMu = 0.0;
    bool stable = false;
};

class DkSolver {
public:
    DkSolver(const UncertainSystem& plant, int nMeasurements, int nControls, const DkOptions& options)
        : plant_(plant), ny_(nMeasurements), nu_(nControls), options_(options),
          cover_(complexCover(plant.blockStructure())) {
        if (options.frequencies.empty()) throw std::invalid_argument("dkIteration: no frequencies");
        if (!std::is_sorted(options.frequencies.begin(), options.frequencies.end()))
            throw std::invalid_argument("dkIteration: the frequencies must be in increasing order");
        fitGrid_ = fitGrid(options.frequencies);
        if (options.maxIterations < 0 || options.maxScalingOrder < 0 || !(options.relativeImprovement >= 0.0) ||
            (optimisesMixedMu(options.method) && !options.evaluateMixedMu) || options.gScalingOrder < 1 ||
            options.fullScalingPoles < 0)
            throw std::invalid_argument("dkIteration: inconsistent options");
    }

    DkResult run() {
        DkResult result;
        auto started = Clock::now();
        Step step = kStep(plant_.lft(), options_.hinf);
        record(result, 0, step, {}, 0.0, started);
        for (int iteration = 1; iteration <= options_.maxIterations; ++iteration) {
            started = Clock::now();
            std::vector<int> orders;
            double fitError = 0.0;
            HinfOptions hinf = options_.hinf;
            // The D-G scaled plant is normalised by the mixed peak: the last controller gives about 1.
            hinf.initialGamma = options_.method == DkMethod::MixedMuDG
                                    ? 1.0
                                    : std::max(step.complexMu.peakUpper, hinf.minGamma * 10.0);
            try {
                step = kStep(scaledPlant(step, orders, fitError), hinf);
            } catch (const std::exception& e) {
                result.stopReason = "D-K step " + std::to_string(iteration) + " failed: " + e.what();
                return result;
            }
            // The objective is mixed mu for the two mixed methods, complex mu otherwise.
            const bool mixedObjective = optimisesMixedMu(options_.method);
            const auto best = [&] { return mixedObjective ? result.bestMixedMu : result.mu; };
            const double previousBest = best();
            record(result, iteration, step, orders, fitError, started);
            if (previousBest - best() < options_.relativeImprovement * previousBest) {
                result.stopReason = "peak mu improved by less than the relative tolerance";
                return result;
            }
        }
        result.stopReason = "maximum number of iterations";
        return result;
    }

private:
    Step kStep(const lti::StateSpace& designPlant, const HinfOptions& hinf) const {
        HinfResult design = hinfSynthesis(designPlant, ny_, nu_, hinf);
        Step step;
        step.gamma = design.gamma;
        step.controller = std::move(design.controller);
        const UncertainSystem closed = plant_.closeLoop(step.controller, ny_, nu_);
        step.stable = spectralAbscissa(closed.lft().A) < 0.0;
        if (!step.stable) throw std::runtime_error("the controller does not stabilise the unscaled plant");
        step.complexMu = robustPerformance(closed, options_.frequencies, RealParameters::AsComplex, false);
        if (options_.method == DkMethod::ComplexMuRepeatedScalars) {
            // The objective: the peak with full D on the repeated scalars (the points keep AB13MD's
            // bounds and diagonal D, from which the next D-step starts).
            const FullScalingPeak full = robustPerformanceFullScalings(closed, step.complexMu, RealParameters::AsComplex);
            step.complexMu.peakUpper = full.upper;
            step.complexMu.peakUpperFrequency = full.frequency;
        }
        if (options_.evaluateMixedMu) {
            step.mixed = robustPerformance(closed, options_.frequencies, RealParameters::AsReal, false);
            step.mixedMu = step.mixed.peakUpper;
        }
        return step;
    }

    // The D of each uncertainty block relative to the performance block, from `mu`'s upper
    // bound, fitted over the grid: one fit and its inverse per row of Delta.
    void fitDScales(const MuAnalysis& mu, std::vector<lti::StateSpace>& left, std::vector<lti::StateSpace>& right,
                    std::vector<int>& orders, double& fitError) const {
        const auto offsets = blockOffsets(cover_);
        const Index performanceRow = structureSize(cover_);
        for (std::size_t b = 0; b < cover_.size(); ++b) {
            std::vector<double> magnitudes;
            for (const auto& point : mu.points) {
                const double ratio = point.d(offsets[b]) / point.d(performanceRow);
                if (!(ratio > 0.0) || !std::isfinite(ratio))
                    throw std::runtime_error("dkIteration: the mu upper bound returned a non-positive D-scale");
                magnitudes.push_back(ratio);
            }
            pushScale(fitHeld(magnitudes, mu, orders, fitError), b, left, right);
        }
    }

    // A block's fitted D and its inverse, once per row of the block.
    void pushScale(const MagnitudeFit& fit, std::size_t block, std::vector<lti::StateSpace>& left,
                   std::vector<lti::StateSpace>& right) const {
        for (int i = 0; i < cover_[block].size; ++i) {
            left.push_back(fit.system);
            right.push_back(inverse(fit.system));
        }
    }

    // Magnitude fit over the grid, held flat beyond it.
    MagnitudeFit fitHeld(std::vector<double> magnitudes, const MuAnalysis& weightsFrom, std::vector<int>& orders,
                         double& fitError) const {
        magnitudes.insert(magnitudes.begin(), fitGrid_.below, magnitudes.front());
        magnitudes.insert(magnitudes.end(), fitGrid_.above, magnitudes.back());
        return fitOnFitGrid(magnitudes, weightsFrom, orders, fitError);
    }

    // Magnitude fit over the fit grid (the grid and the held points beyond it); logs its order.
    MagnitudeFit fitOnFitGrid(const std::vector<double>& magnitudes, const MuAnalysis& weightsFrom,
                              std::vector<int>& orders, double& fitError) const {
        const MagnitudeFit fit = fitMagnitudeUpToOrder(fitGrid_.frequencies, magnitudes, options_.maxScalingOrder,
                                                       options_.scalingFitTolerance, fitWeights(weightsFrom));
        orders.push_back(fit.order);
        fitError = std::max(fitError, fit.maxLog10Error);
        return fit;
    }

    lti::StateSpace scaledPlant(const Step& previous, std::vector<int>& orders, double& fitError) const {
        switch (options_.method) {
        case DkMethod::MixedMuDG: return dgScaledPlant(previous, orders, fitError);
        case DkMethod::ComplexMuRepeatedScalars: return fullDScaledPlant(previous, orders, fitError);
        default: return dScaledPlant(previous, orders, fitError);
        }
    }

    // D-step with full D on the repeated scalars: the diagonal fits of the complex bound, then on
    // each repeated block a mixing T_b fitted on the diagonally scaled closed loop; the block's
    // rows are scaled by T_b diag(d), its columns by diag(d)^-1 T_b^-1.
    lti::StateSpace fullDScaledPlant(const Step& previous, std::vector<int>& orders, double& fitError) const {
        std::vector<lti::StateSpace> left, right;
        fitDScales(previous.complexMu, left, right, orders, fitError);
        const lti::StateSpace M = squaredForPerformance(plant_.closeLoop(previous.controller, ny_, nu_));
        const BlockStructure blocks = plant_.blockStructure();
        const auto offsets = blockOffsets(blocks);
        std::vector<std::pair<Index, Index>> repeated;
        for (std::size_t b = 0; b < blocks.size(); ++b)
            if (isRepeated(blocks[b])) repeated.push_back({offsets[b], blocks[b].size});
        // Poles spread evenly in log frequency over the grid.
        std::vector<double> poles;
        const double lo = options_.frequencies.front(), hi = options_.frequencies.back();
        for (int i = 0; i < options_.fullScalingPoles; ++i)
            poles.push_back(lo * std::pow(hi / lo, (i + 0.5) / options_.fullScalingPoles));
        const FullDScaling full = fitFullDScaling(scaledByFit(M, left, 1.0, true), fitGrid_.frequencies, repeated, poles);
        for (const auto& factor : full.factors) orders.push_back(int(factor.states()));
        std::vector<lti::StateSpace> rowScales, columnScales;
        for (std::size_t b = 0, mixing = 0; b < blocks.size(); ++b) {
            const std::vector<lti::StateSpace> rows(left.begin() + offsets[b], left.begin() + offsets[b] + blocks[b].size),
                columns(right.begin() + offsets[b], right.begin() + offsets[b] + blocks[b].size);
            if (isRepeated(blocks[b])) {
                rowScales.push_back(lti::series(lti::append(rows), full.factors[mixing]));
                columnScales.push_back(lti::series(full.inverses[mixing++], lti::append(columns)));
                continue;
            }
            rowScales.insert(rowScales.end(), rows.begin(), rows.end());
            columnScales.insert(columnScales.end(), columns.begin(), columns.end());
        }
        return scaledBy(columnScales, rowScales, plant_.lft().outputCount() - plant_.deltaChannels());
    }

    // D-step of complex mu: the plant becomes diag(D, I) P diag(D^-1, I) (diag(w D, w I, I) on the
    // left when weighted towards mixed mu).
    lti::StateSpace dScaledPlant(const Step& previous, std::vector<int>& orders, double& fitError) const {
        const MuAnalysis& mu = previous.complexMu;
        std::vector<lti::StateSpace> left, right;
        fitDScales(mu, left, right, orders, fitError);
        const lti::StateSpace& P = plant_.lft();
        const Index d = plant_.deltaChannels();
        std::vector<lti::StateSpace> outputScales = left;
        Index unscaledOutputs = P.outputCount() - d;
        if (options_.method == DkMethod::WeightedTowardsMixedMu) {
            // w(j omega) ~ mixed mu / complex mu: the K-step's norm then tracks mixed mu.
            std::vector<double> ratio;
            for (std::size_t k = 0; k < mu.points.size(); ++k) {
                ratio.push_back(previous.mixed.points[k].upper / mu.points[k].upper);
                if (!(ratio.back() > 0.0) || !std::isfinite(ratio.back()))
                    throw std::runtime_error("dkIteration: mixed mu is zero or not finite where complex mu is not");
            }
            const MagnitudeFit w = fitHeld(ratio, previous.mixed, orders, fitError);
            for (auto& s : outputScales) s = lti::series(s, w.system);
            const Index errors = P.outputCount() - d - ny_;
            for (Index i = 0; i < errors; ++i) outputScales.push_back(w.system);
            unscaledOutputs = ny_;
        }
        return scaledBy(right, outputScales, unscaledOutputs);
    }

    // diag(outputScales, I) P diag(right, I), with P's signal names.
    lti::StateSpace scaledBy(const std::vector<lti::StateSpace>& right, const std::vector<lti::StateSpace>& outputScales,
                             Index unscaledOutputs) const {
        const lti::StateSpace& P = plant_.lft();
        lti::StateSpace scaled = lti::series(lti::series(diagonalScaling(right, P.inputCount() - plant_.deltaChannels()), P),
                                             diagonalScaling(outputScales, unscaledOutputs));
        scaled.inputs = P.inputs;
        scaled.outputs = P.outputs;
        return scaled;
    }

    // The cover block of each row of Delta.
    std::vector<int> rowBlocks() const {
        std::vector<int> blocks;
        for (std::size_t b = 0; b < cover_.size(); ++b) blocks.insert(blocks.end(), cover_[b].size, int(b));
        return blocks;
    }

    // D M D^-1 / beta over the fit grid, D the fitted scales (rows of Delta; 1 elsewhere). A
    // diagonal phase is a unitary similarity, which no diagonal D or G changes, so |D| does for
    // those; a full mixing applied after D needs D's phase (withPhase).
    std::vector<Eigen::MatrixXcd> scaledByFit(const lti::StateSpace& M, const std::vector<lti::StateSpace>& left,
                                              double beta, bool withPhase = false) const {
        const FrequencyResponse response(M);
        std::vector<Eigen::MatrixXcd> N(fitGrid_.frequencies.size());
        parallelFor(N.size(), [&](std::size_t k) {
            const double w = fitGrid_.frequencies[k];
            Eigen::VectorXcd dh = Eigen::VectorXcd::Ones(M.outputCount());
            for (std::size_t i = 0; i < left.size(); ++i) dh(Index(i)) = lti::freqResponse(left[i], w)(0, 0);
            if (withPhase) {
                N[k] = dh.asDiagonal() * response.at(w) * dh.cwiseInverse().asDiagonal() / beta;
                return;
            }
            const Eigen::VectorXd magnitude = dh.cwiseAbs();
            N[k] = magnitude.asDiagonal() * response.at(w) * magnitude.cwiseInverse().asDiagonal() / beta;
        });
        return N;
    }

    // The fitted D of each block times the factors over the fit grid, fitted again.
    void refitDScales(const std::vector<Eigen::VectorXd>& factors, std::vector<lti::StateSpace>& left,
                      std::vector<lti::StateSpace>& right, const MuAnalysis& weightsFrom, std::vector<int>& orders,
                      double& fitError) const {
        const auto offsets = blockOffsets(cover_);
        std::vector<lti::StateSpace> newLeft, newRight;
        for (std::size_t b = 0; b < cover_.size(); ++b) {
            std::vector<double> magnitudes;
            for (std::size_t k = 0; k < fitGrid_.frequencies.size(); ++k)
                magnitudes.push_back(std::abs(lti::freqResponse(left[offsets[b]], fitGrid_.frequencies[k])(0, 0)) *
                                     factors[k](offsets[b]));
            pushScale(fitOnFitGrid(magnitudes, weightsFrom, orders, fitError), b, newLeft, newRight);
        }
        left = std::move(newLeft);
        right = std::move(newRight);
    }

    // D-G step: the plant scaled by a fitted D (of complex mu: the mixed bound's D jumps between
    // frequencies), normalised by the last mixed peak beta, with a G fitted for that D on the last
    // closed loop (dg_scaling_fit.hpp) and realised on each real channel by the two-port of its
    // J-spectral factor (g_scaling_transform.hpp). The K-step's norm is then below 1 only when the
    // D-G bound proves mixed mu below beta.
    lti::StateSpace dgScaledPlant(const Step& previous, std::vector<int>& orders, double& fitError) const {
        const double beta = previous.mixed.peakUpper;
        std::vector<lti::StateSpace> left, right;
        std::vector<int> firstOrders;  // the log keeps the orders of the refitted D
        double firstError = 0.0;
        fitDScales(previous.complexMu, left, right, firstOrders, firstError);
        const lti::StateSpace& P = plant_.lft();
        const Index d = plant_.deltaChannels();
        const lti::StateSpace M = squaredForPerformance(plant_.closeLoop(previous.controller, ny_, nu_));
        const std::vector<bool> real = realRows(plant_.blockStructure());
        // First D and G together (D adjusted around its fit), then G alone for the refitted D.
        const DgScaling joint = fitDgScaling(scaledByFit(M, left, beta), fitGrid_.frequencies, real,
                                             options_.gScalingOrder, rowBlocks());
        refitDScales(joint.dFactors, left, right, previous.complexMu, orders, fitError);
        const DgScaling g = fitDgScaling(scaledByFit(M, left, beta), fitGrid_.frequencies, real, options_.gScalingOrder);
        for (auto& scale : left) {
            scale.C /= beta;
            scale.D /= beta;
        }
        const Index rest = P.outputCount() - d - ny_;
        std::vector<lti::StateSpace> outputScales = left;
        outputScales.push_back(lti::staticGain(Eigen::MatrixXd::Identity(rest, rest) / beta));
        lti::StateSpace scaled = scaledBy(right, outputScales, ny_);
        // Each real channel closes through its two-port: new input v_i, new output c_i.
        scaled.inputs.resize(P.inputCount());
        scaled.outputs.resize(P.outputCount());
        for (Index i = 0; i < P.inputCount(); ++i) scaled.inputs[i] = "scaled_in" + std::to_string(i);
        for (Index i = 0; i < P.outputCount(); ++i) scaled.outputs[i] = "scaled_out" + std::to_string(i);
        std::vector<std::string> inputs = scaled.inputs, outputs = scaled.outputs;
        std::vector<lti::StateSpace> blocks{scaled};
        for (Index i = 0; i < d; ++i) {
            if (!real[i]) continue;
            lti::StateSpace port = gScalingTransform(g.h[i]).twoPort;
            const std::string v = "g_in" + std::to_string(i), c = "g_out" + std::to_string(i);
            port.inputs = {v, scaled.outputs[i]};
            port.outputs = {c, scaled.inputs[i]};
            blocks.push_back(port);
            inputs[i] = v;
            outputs[i] = c;
        }
        lti::StateSpace transformed = lti::connect(blocks, inputs, outputs);
        transformed.inputs = P.inputs;
        transformed.outputs = P.outputs;
        return transformed;
    }

    // The fit matters where mu is close to its peak (the next K-step is limited there); elsewhere a
    // rougher D leaves margin. The held points beyond the grid only keep the fit flat.
    std::vector<double> fitWeights(const MuAnalysis& mu) const {
        std::vector<double> weights(fitGrid_.below, kHeldWeight);
        for (const auto& point : mu.points) weights.push_back(std::pow(point.upper / mu.peakUpper, kWeightExponent));
        weights.insert(weights.end(), fitGrid_.above, kHeldWeight);
        return weights;
    }

    void record(DkResult& result, int iteration, const Step& step, std::vector<int> orders, double fitError,
                Clock::time_point started) const {
        DkIterationLog entry;
        entry.iteration = iteration;
        entry.muPeak = step.complexMu.peakUpper;
        entry.muPeakFrequency = step.complexMu.peakUpperFrequency;
        entry.mixedMuPeak = step.mixedMu;
        entry.gamma = step.gamma;
        entry.controllerOrder = static_cast<int>(step.controller.states());
        entry.scalingOrders = std::move(orders);
        entry.scalingFitError = fitError;
        entry.closedLoopStable = step.stable;
        entry.seconds = std::chrono::duration<double>(Clock::now() - started).count();
        result.log.push_back(entry);
        if (iteration == 0 || entry.muPeak < result.mu) {
            result.controller = step.controller;
            result.mu = entry.muPeak;
            result.mixedMu = entry.mixedMuPeak;
            result.bestIteration = iteration;
        }
        if (options_.evaluateMixedMu && (iteration == 0 || entry.mixedMuPeak < result.bestMixedMu)) {
            result.bestMixedController = step.controller;
            result.bestMixedMu = entry.mixedMuPeak;
            result.bestMixedIteration = iteration;
        }
    }

    const UncertainSystem& plant_;
    int ny_, nu_;
    const DkOptions& options_;
    BlockStructure cover_;
    FitGrid fitGrid_;
};

}  // namespace

bool optimisesMixedMu(DkMethod method) {
    return method == DkMethod::MixedMuDG || method == DkMethod::WeightedTowardsMixedMu;
}

DkResult dkIteration(const UncertainSystem& plant, int nMeasurements, int nControls, const DkOptions& options) {
    return DkSolver(plant, nMeasurements, nControls, options).run();
}

}  // namespace avcosim::robust
