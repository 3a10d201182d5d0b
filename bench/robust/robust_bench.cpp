// Speed of the robust numerics on the nominal generalized plant of the robust study (11 states:
// three carts, actuator, disturbance colouring and the three performance weights).
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/lti/sum_block.hpp"
#include "core/lti/transfer_function.hpp"
#include "core/robust/dk_iteration.hpp"
#include "core/robust/hinf_synthesis.hpp"
#include "core/robust/model_reduction.hpp"
#include "core/robust/mu_analysis.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust/stability.hpp"
#include "core/robust/uncertain_system.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace avcosim;

// Carts of unit mass, springs k and dampers b to each neighbour and wall; fs on cart 3, ds on
// cart 1; outputs x2 and the accelerations of carts 2 and 3 without direct force terms.
lti::StateSpace threeCarts(double k, double b) {
    Eigen::Matrix3d stiffness, damping;
    stiffness << -2 * k, k, 0, k, -2 * k, k, 0, k, -2 * k;
    damping << -2 * b, b, 0, b, -2 * b, b, 0, b, -2 * b;
    lti::StateSpace p;
    p.A.setZero(6, 6);
    p.A.topRightCorner(3, 3).setIdentity();
    p.A.bottomLeftCorner(3, 3) = stiffness;
    p.A.bottomRightCorner(3, 3) = damping;
    p.B.setZero(6, 2);
    p.B(5, 0) = 1.0;  // fs on cart 3
    p.B(3, 1) = 1.0;  // ds on cart 1
    p.C.setZero(3, 6);
    p.C(0, 1) = 1.0;
    p.C.row(1) = p.A.row(4);
    p.C.row(2) = p.A.row(5);
    p.D.setZero(3, 2);
    p.inputs = {"fs", "ds"};
    p.outputs = {"xm2", "am2", "am3"};
    return p;
}

// The weights and sums shared by the nominal and the uncertain generalized plants.
std::vector<lti::StateSpace> weightsAndSensors() {
    return {
        lti::tf({0.25}, {1, 0.25}, "dist", "ds"),
        lti::tf({15, 15 * 50}, {1, 500}, "u", "e1"),
        lti::tf({1 / 0.28, 0.15 / 0.28}, {1, 16}, "am2", "e2"),
        lti::tf({1 / 70.0, 20 / 70.0}, {1, 0.15}, "am3", "e3"),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.001), {"noise1"}, {"nu1"}),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.05), {"noise2"}, {"nu2"}),
        lti::sumblk("m1 = am2 + nu1"),
        lti::sumblk("m2 = am3 + nu2"),
    };
}

lti::StateSpace nominalGeneralizedPlant() {
    std::vector<lti::StateSpace> blocks = weightsAndSensors();
    blocks.push_back(threeCarts(2.0, 0.01));
    blocks.push_back(lti::tf({50}, {1, 50}, "u", "fs"));
    return lti::connect(blocks, {"dist", "noise1", "noise2", "u"}, {"e1", "e2", "e3", "m1", "m2"});
}

// A smaller uncertainty set than the study's: k in [1.5, 2.5] (b fixed at 0.01), the actuator
// uncertainty ActNom (1 + Wunc unc) with |unc| <= 0.35 and the delay cover fs = fa (1 + Wunmod
// deltaT) with |deltaT| <= 0.4.
robust::UncertainSystem uncertainGeneralizedPlant() {
    const robust::PulledOutParameters carts =
        robust::pullOutParameters([](const std::vector<double>& p) { return threeCarts(p[0], 0.01); }, {{"k", 2.0, 1.5, 2.5}});
    const double c = std::sqrt(5.0 / 0.84);  // makeweight(0.4, 2, 1.5): |W(2j)| = 1
    std::vector<lti::StateSpace> blocks = weightsAndSensors();
    blocks.push_back(carts.system);
    blocks.push_back(lti::sumblk("v = u + wu"));
    blocks.push_back(lti::tf({1.5, 0.4 * c}, {1, c}, "unc_in1", "wu"));
    blocks.push_back(lti::sumblk("unc_out1 = u"));
    blocks.push_back(lti::tf({50}, {1, 50}, "v", "fa"));
    blocks.push_back(lti::sumblk("deltaT_out1 = fa"));
    blocks.push_back(lti::tf({2.1, 0}, {1, 40}, "deltaT_in1", "wt"));
    blocks.push_back(lti::sumblk("fs = fa + wt"));
    std::vector<std::string> inputs, outputs;
    for (int i = 1; i <= carts.parameters.front().size; ++i) {
        inputs.push_back(robust::deltaInputName("k", i));
        outputs.push_back(robust::deltaOutputName("k", i));
    }
    for (const std::string name : {"unc", "deltaT"}) {
        inputs.push_back(name + "_in1");
        outputs.push_back(name + "_out1");
    }
    inputs.insert(inputs.end(), {"dist", "noise1", "noise2", "u"});
    outputs.insert(outputs.end(), {"e1", "e2", "e3", "m1", "m2"});
    auto elements = carts.parameters;
    elements.push_back(robust::complexBlock("unc", 1, 0.35));
    elements.push_back(robust::complexBlock("deltaT", 1, 0.4));
    return robust::UncertainSystem(lti::connect(blocks, inputs, outputs), elements);
}

void HinfSynthesisOfTheNominalPlant(benchmark::State& state) {
    const lti::StateSpace P = nominalGeneralizedPlant();
    robust::HinfResult result;
    for (auto _ : state) {
        result = robust::hinfSynthesis(P, 2, 1);
    }
    state.counters["states"] = static_cast<double>(P.states());
    state.counters["gamma"] = result.gamma;
    state.counters["norm_ab13dd"] = result.closedLoopNormAb13dd;
    state.counters["norm_sweep"] = result.closedLoopNormSweep;
    state.counters["sb10fd_calls"] = result.iterations;
}
BENCHMARK(HinfSynthesisOfTheNominalPlant)->Unit(benchmark::kMillisecond);

std::vector<double> grid100() {
    std::vector<double> grid;
    for (int i = 0; i < 100; ++i) grid.push_back(std::pow(10.0, -2.0 + 5.0 * i / 99));
    return grid;
}

// The H-infinity closed loop (dist, noise1, noise2 -> e1, e2, e3) seen as a robust performance
// problem with one 3x3 complex block: 100 frequencies of the AB13MD upper bound.
void MuUpperBoundSweep100(benchmark::State& state) {
    const robust::HinfResult design = robust::hinfSynthesis(nominalGeneralizedPlant(), 2, 1);
    const robust::BlockStructure blocks{{robust::BlockKind::ComplexFull, 1}, {robust::BlockKind::ComplexFull, 2}};
    const auto grid = grid100();
    double peak = 0.0;
    for (auto _ : state) {
        peak = robust::muAnalysis(design.closedLoop, blocks, grid, state.range(0) != 0).peakUpper;
    }
    state.counters["mu_peak"] = peak;
}
BENCHMARK(MuUpperBoundSweep100)->Arg(0)->Arg(1)->ArgNames({"with_lower"})->Unit(benchmark::kMillisecond);

// Robust performance of the uncertain plant's H-infinity loop (k and b repeated three times):
// the peak with full D-G scalings on the repeated reals, refined from an AB13MD sweep of 100
// frequencies (the sweep not timed).
void FullScalingPeak(benchmark::State& state) {
    const robust::UncertainSystem P = uncertainGeneralizedPlant();
    const robust::UncertainSystem loop = P.closeLoop(robust::hinfSynthesis(P.lft(), 2, 1).controller, 2, 1);
    const robust::MuAnalysis diagonal = robust::robustPerformance(loop, grid100());
    robust::FullScalingPeak peak;
    for (auto _ : state) peak = robust::robustPerformanceFullScalings(loop, diagonal);
    state.counters["ab13md_peak"] = diagonal.peakUpper;
    state.counters["full_scaling_peak"] = peak.upper;
    state.counters["lower_peak"] = diagonal.peakLower;
    state.counters["frequencies_refined"] = peak.frequenciesRefined;
}
BENCHMARK(FullScalingPeak)->Unit(benchmark::kMillisecond);

// The whole DK iteration on the uncertain plant (60 frequencies, D-scales up to order 2), complex
// (method:0), D-G-K (method:1) or complex with full D on k and b (method:2), then the
// balanced-truncation curve of the best mixed-mu controller.
// Each run prints its log.
void DkIterationOnTheUncertainPlant(benchmark::State& state) {
    const robust::UncertainSystem P = uncertainGeneralizedPlant();
    robust::DkOptions options;
    options.frequencies = lti::logspace(-2, 3, 60);
    options.maxIterations = 4;
    options.maxScalingOrder = 2;
    constexpr robust::DkMethod kMethods[] = {robust::DkMethod::ComplexMu, robust::DkMethod::MixedMuDG,
                                             robust::DkMethod::ComplexMuRepeatedScalars};
    options.method = kMethods[state.range(0)];
    robust::DkResult dk;
    for (auto _ : state) {
        dk = robust::dkIteration(P, 2, 1, options);
    }
    std::printf("uncertain plant: %ld states, %ld Delta channels; stop: %s\n", static_cast<long>(P.lft().states()),
                static_cast<long>(P.deltaChannels()), dk.stopReason.c_str());
    for (const auto& e : dk.log)
        std::printf("  iteration %d: mu %.4f at %.3g rad/s, mixed %.4f, gamma %.4f, order %d, D fit %.3f decade, %.2f s\n",
                    e.iteration, e.muPeak, e.muPeakFrequency, e.mixedMuPeak, e.gamma, e.controllerOrder,
                    e.scalingFitError, e.seconds);
    const int order = static_cast<int>(dk.bestMixedController.states());
    for (int r = order; r >= 1; r -= std::max(1, order / 6)) {
        const lti::StateSpace K = robust::reduceOrder(dk.bestMixedController, r);
        const robust::UncertainSystem closed = P.closeLoop(K, 2, 1);
        if (robust::spectralAbscissa(closed.lft().A) >= 0.0) {
            std::printf("  reduced to %d: nominal loop unstable\n", r);
            continue;
        }
        std::printf("  reduced to %d: mixed mu %.4f\n", r,
                    robust::robustPerformance(closed, options.frequencies, robust::RealParameters::AsReal, false).peakUpper);
    }
    state.counters["mu_complex"] = dk.mu;
    state.counters["mu_mixed"] = dk.bestMixedMu;
    state.counters["order"] = static_cast<double>(dk.controller.states());
    state.counters["iterations"] = static_cast<double>(dk.log.size());
}
BENCHMARK(DkIterationOnTheUncertainPlant)->Arg(0)->Arg(1)->Arg(2)->ArgNames({"method"})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
