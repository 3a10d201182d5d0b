// Cost of the LtiController's per-step work (held-input map and output), of preparing the map,
// and of a Riccati solution, for controller orders typical of the study (2 to 30 states).
#include "core/lti/held_input_stepper.hpp"
#include "core/lti/riccati.hpp"

#include <benchmark/benchmark.h>

namespace {

using avcosim::lti::HeldInputStepper;
using avcosim::lti::StateSpace;

// A stable random controller with 2 inputs and 1 output; the seed keeps it the same every run.
StateSpace randomController(int n) {
    std::srand(7);
    StateSpace sys;
    sys.A = Eigen::MatrixXd::Random(n, n) - 2.0 * n * Eigen::MatrixXd::Identity(n, n);
    sys.B = Eigen::MatrixXd::Random(n, 2);
    sys.C = Eigen::MatrixXd::Random(1, n);
    sys.D = Eigen::MatrixXd::Random(1, 2);
    return sys;
}

void stepAndOutput(benchmark::State& state) {
    HeldInputStepper stepper(randomController(static_cast<int>(state.range(0))));
    stepper.prepare(1.0 / 1600.0);
    const Eigen::VectorXd y = Eigen::VectorXd::Ones(2);
    Eigen::VectorXd u(1);
    for (auto _ : state) {
        stepper.advance(y);
        stepper.output(y, u);
        benchmark::DoNotOptimize(u.data());
    }
}
BENCHMARK(stepAndOutput)->Arg(2)->Arg(11)->Arg(30);

void prepareMap(benchmark::State& state) {
    HeldInputStepper stepper(randomController(static_cast<int>(state.range(0))));
    double h = 1e-3;
    for (auto _ : state) {
        h = h == 1e-3 ? 2e-3 : 1e-3;  // a new step size each time: the matrix exponential is redone
        stepper.prepare(h);
    }
}
BENCHMARK(prepareMap)->Arg(2)->Arg(11)->Arg(30);

void care(benchmark::State& state) {
    const StateSpace sys = randomController(static_cast<int>(state.range(0)));
    const Eigen::MatrixXd Q = sys.C.transpose() * sys.C + Eigen::MatrixXd::Identity(sys.states(), sys.states());
    const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2);
    for (auto _ : state) benchmark::DoNotOptimize(avcosim::lti::solveCare(sys.A, sys.B, Q, R).data());
}
BENCHMARK(care)->Arg(2)->Arg(11)->Arg(30)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
