// Master overhead: one communication step of the closed loop through the packed units
// (DisturbanceSource, ThreeCartPlant, LtiController: their C ABI calls, the value copies, one
// CSV column) vs the same plant + controller computed directly, as the exact discretised
// closed loop driven by the same coloured noise, in one loop. Printed, not asserted.
// Needs the packed units (AVCOSIM_FMU_DIR or the build tree's fmus/).
#include "master/stepping/run_requests.hpp"
#include "master/studies/closed_loop/closed_loop_study.hpp"

#include "core/lti/interconnect.hpp"
#include "core/signal/coloured_noise.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <unistd.h>

namespace avcosim::master {
namespace {

constexpr double kStep = 0.01;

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

double directSecondsPerStep = 0.0;

void DirectClosedLoopStep(benchmark::State& state) {
    const lti::StateSpace loop =
        lti::discretizeZoh(lti::connect({design().plant, design().controller}, {"d"}, {"x2"}), kStep);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(loop.states()), next(loop.states());
    signal::ColouredNoise noise(1.0, 0.25, 0.25, 1);
    const auto begin = std::chrono::steady_clock::now();
    for (auto _ : state) {
        const double d = noise.advance(kStep);
        next.noalias() = loop.A * x + loop.B.col(0) * d;
        x.swap(next);
        benchmark::DoNotOptimize((loop.C.row(0) * x).value());
    }
    directSecondsPerStep = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() /
                           static_cast<double>(state.iterations());
}

double secondsToRun(const std::filesystem::path& ssd, Algorithm algorithm, double stop) {
    const auto begin = std::chrono::steady_clock::now();
    runSystemFile(ssd, {{std::nullopt, stop, kStep}, algorithm, {"plant.x2"}, benchFolder() / "x2.csv"});
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

// Loading, unpacking and initializing the units is paid once per run: the difference between a
// long and a short run, divided by the extra steps, is the cost of a step alone.
void CoSimulatedClosedLoopStep(benchmark::State& state) {
    const auto algorithm = state.range(0) == 0 ? Algorithm::Jacobi : Algorithm::GaussSeidel;
    const auto ssd = benchFolder() / "closed_loop.ssd";
    writeClosedLoopSystem(design(), {true, 100.0}, ssd);
    constexpr double kShort = 10.0, kLong = 100.0;
    const double extraSteps = (kLong - kShort) / kStep;
    double perStep = 0.0;
    for (auto _ : state) {
        perStep = (secondsToRun(ssd, algorithm, kLong) - secondsToRun(ssd, algorithm, kShort)) / extraSteps;
        state.SetIterationTime(perStep);
    }
    state.SetLabel(algorithmName(algorithm));
    if (directSecondsPerStep > 0.0) state.counters["ratio_to_direct"] = perStep / directSecondsPerStep;
}

BENCHMARK(DirectClosedLoopStep)->Unit(benchmark::kNanosecond);
BENCHMARK(CoSimulatedClosedLoopStep)->Arg(0)->Arg(1)->UseManualTime()->Iterations(3)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace avcosim::master

BENCHMARK_MAIN();
