// Throughput of `avcosim campaign` as a whole command (MPI start-up, the controllers' design, the
// cases, the gathering and the products): cases per second on 1 and on 2 processes (mpirun), and
// the parallel efficiency rate(2) / (2 rate(1)). The campaign: kPlants plants, kStopTime s each.
// Assumes a machine with at least 2 free cores; a loaded machine lowers the 2-process figure, which
// the CPU seconds per case (all processes together) tell apart from the campaign's own overhead.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace {

constexpr int kPlants = 8;
constexpr const char* kStopTime = "30";  // the default campaign's cases
constexpr int kCases = kPlants * 6;  // 3 controllers (open loop included) x 2 disturbances

std::map<int, double> casesPerSecond, cpuPerCase;  // by process count

// CPU seconds of the children waited for so far (mpirun and, through it, its ranks).
double childrenCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Runs the command; false when it could not start or did not exit with 0.
bool runCommand(const std::vector<std::string>& command) {
    std::vector<char*> argv;
    for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return false;
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void BM_Campaign(benchmark::State& state) {
    const int processes = static_cast<int>(state.range(0));
    const auto folder = std::filesystem::temp_directory_path() / ("avcosim_campaign_bench_" + std::to_string(processes));
    for (auto _ : state) {
        std::filesystem::remove_all(folder);
        const double cpuBefore = childrenCpuSeconds();
        const auto start = std::chrono::steady_clock::now();
        const bool ok = runCommand({MPIEXEC, "-np", std::to_string(processes), "--oversubscribe", "--allow-run-as-root",
                                    AVCOSIM_EXE, "campaign", "--samples", std::to_string(kPlants), "--stop-time",
                                    kStopTime, "--output", folder.string()});
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!ok) {
            state.SkipWithError("avcosim campaign failed");
            break;
        }
        state.SetIterationTime(seconds);
        casesPerSecond[processes] = kCases / seconds;
        state.counters["cases_per_s"] = kCases / seconds;
        state.counters["s_per_case"] = seconds / kCases;
        // CPU per case: what the cases cost whatever else the machine runs.
        cpuPerCase[processes] = (childrenCpuSeconds() - cpuBefore) / kCases;
        state.counters["cpu_s_per_case"] = cpuPerCase[processes];
    }
    std::filesystem::remove_all(folder);
}
BENCHMARK(BM_Campaign)->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    if (casesPerSecond.contains(1) && casesPerSecond.contains(2)) {
        std::printf("campaign of %d cases: %.2f cases/s on 1 process, %.2f on 2, parallel efficiency %.0f %%\n", kCases,
                    casesPerSecond[1], casesPerSecond[2], 100.0 * casesPerSecond[2] / (2.0 * casesPerSecond[1]));
        std::printf("CPU per case: %.3f s on 1 process, %.3f s on 2 (the work's efficiency %.0f %%)\n", cpuPerCase[1],
                    cpuPerCase[2], 100.0 * cpuPerCase[1] / cpuPerCase[2]);
    }
    return 0;
}
