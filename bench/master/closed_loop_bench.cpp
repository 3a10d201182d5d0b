// The master's cost per communication step on the closed loop (DisturbanceSource, ThreeCartPlant,
// LtiController at h = 0.01 s), three ways in one run:
//  - Core: the same plant and controller as one exact discretised closed loop driven by the same
//    coloured noise, no unit at all;
//  - UnitsCalledDirectly: the packed units stepped by a hand-written loop on their fmi2 functions;
//  - MasterStep: the master's loop (Jacobi, Gauss-Seidel), the recorded column kept in memory and,
//    with csv = 1, written to CSV as `avcosim run` does.
// Each figure is the CPU time of the step loop alone (loading and initialising the units left out); the ratios
// are those of the fastest of the iterations (the machine is shared: interference only adds) to
// the fastest direct loop and to the core. Printed, not asserted. Needs the packed units
// (AVCOSIM_FMU_DIR or the build tree's fmus/).
#include "bench/master/step_loop_timing.hpp"
#include "master/studies/closed_loop/closed_loop_setup.hpp"
#include "master/studies/closed_loop/closed_loop_study.hpp"

#include "core/lti/interconnect.hpp"
#include "core/signal/coloured_noise.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <unistd.h>

namespace avcosim::master {
namespace {

constexpr double kStep = 0.01;
constexpr double kStopTime = 100.0;  // 10 000 steps per run

std::filesystem::path benchFolder() {
    static const auto folder = [] {
        auto f = std::filesystem::temp_directory_path() / ("avcosim_bench_" + std::to_string(::getpid()));
        std::filesystem::create_directories(f);
        return f;
    }();
    return folder;
}

const ClosedLoopDesign& design() {
    static const ClosedLoopDesign d = designClosedLoopOnPackedPlant(benchFolder());
    return d;
}

const SystemDescription& system() {
    static const SystemDescription s = closedLoopSystem(design(), {true, kStopTime});
    return s;
}

const TimeGrid grid(0.0, kStopTime, kStep);
const std::vector<std::string> recorded{kX2Column};
double coreSecondsPerStep = 0.0, directSecondsPerStep = 0.0;

void CoreClosedLoopStep(benchmark::State& state) {
    const lti::StateSpace loop =
        lti::discretizeZoh(lti::connect({design().plant, design().controller}, {"d"}, {"x2"}), kStep);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(loop.states()), next(loop.states());
    signal::ColouredNoise noise(1.0, 0.25, 0.25, 1);
    const double begin = bench::threadCpuSeconds();
    for (auto _ : state) {
        const double d = noise.advance(kStep);
        next.noalias() = loop.A * x + loop.B.col(0) * d;
        x.swap(next);
        benchmark::DoNotOptimize((loop.C.row(0) * x).value());
    }
    coreSecondsPerStep = (bench::threadCpuSeconds() - begin) / static_cast<double>(state.iterations());
}

// The direct loop steps in the master's Gauss-Seidel order, so that both compute the same values.
void UnitsCalledDirectly(benchmark::State& state) {
    const auto order = bench::timeMasterLoop(system(), TimeGrid(0.0, 1.0, kStep), Algorithm::GaussSeidel,
                                             recorded, std::nullopt).steppingOrder;
    directSecondsPerStep = 1e9;
    for (auto _ : state) {
        const double perStep = bench::DirectUnitLoop(system(), order, recorded).run(grid);
        directSecondsPerStep = std::min(directSecondsPerStep, perStep);
        state.SetIterationTime(perStep);
    }
    state.counters["ratio_to_core"] = directSecondsPerStep / coreSecondsPerStep;
}

void MasterStep(benchmark::State& state) {
    const auto algorithm = state.range(0) == 0 ? Algorithm::Jacobi : Algorithm::GaussSeidel;
    const bool csv = state.range(1) != 0;
    double fastest = 1e9;
    bool same = true;
    for (auto _ : state) {
        const auto run = bench::timeMasterLoop(system(), grid, algorithm, recorded,
                                               csv ? std::optional(benchFolder() / "x2.csv") : std::nullopt);
        fastest = std::min(fastest, run.secondsPerStep);
        if (algorithm == Algorithm::GaussSeidel) {
            bench::DirectUnitLoop direct(system(), run.steppingOrder, recorded);
            direct.run(grid);
            same = same && bench::sameValues(run.series, direct.columns());
        }
        state.SetIterationTime(run.secondsPerStep);
    }
    state.SetLabel(std::string(algorithmName(algorithm)) + (csv ? " +csv" : " memory") +
                   (algorithm == Algorithm::GaussSeidel ? (same ? ", same values as direct" : ", VALUES DIFFER")
                                                        : ""));
    state.counters["ratio_to_direct"] = fastest / directSecondsPerStep;
    state.counters["ratio_to_core"] = fastest / coreSecondsPerStep;
}

BENCHMARK(CoreClosedLoopStep)->Unit(benchmark::kNanosecond);
BENCHMARK(UnitsCalledDirectly)->UseManualTime()->Iterations(5)->Unit(benchmark::kNanosecond);
BENCHMARK(MasterStep)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"gauss_seidel", "csv"})
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace avcosim::master

BENCHMARK_MAIN();
