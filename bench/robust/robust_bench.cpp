// Speed of the robust numerics on the nominal generalized plant of the robust study (11 states:
// three carts, actuator, disturbance colouring and the three performance weights).
#include "lti/interconnect.hpp"
#include "lti/sum_block.hpp"
#include "lti/transfer_function.hpp"
#include "robust/hinf_synthesis.hpp"
#include "robust/mu_analysis.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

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

lti::StateSpace nominalGeneralizedPlant() {
    const std::vector<lti::StateSpace> blocks{
        threeCarts(2.0, 0.01),
        lti::tf({50}, {1, 50}, "u", "fs"),
        lti::tf({0.25}, {1, 0.25}, "dist", "ds"),
        lti::tf({15, 15 * 50}, {1, 500}, "u", "e1"),
        lti::tf({1 / 0.28, 0.15 / 0.28}, {1, 16}, "am2", "e2"),
        lti::tf({1 / 70.0, 20 / 70.0}, {1, 0.15}, "am3", "e3"),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.001), {"noise1"}, {"nu1"}),
        lti::staticGain(Eigen::MatrixXd::Constant(1, 1, 0.05), {"noise2"}, {"nu2"}),
        lti::sumblk("m1 = am2 + nu1"),
        lti::sumblk("m2 = am3 + nu2"),
    };
    return lti::connect(blocks, {"dist", "noise1", "noise2", "u"}, {"e1", "e2", "e3", "m1", "m2"});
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

}  // namespace

BENCHMARK_MAIN();
