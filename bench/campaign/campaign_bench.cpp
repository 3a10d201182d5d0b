// Throughput of `avcosim campaign` as a whole command (MPI start-up, the controllers' design, the
// cases, the gathering and the products): cases per second on 1 and on 2 processes (mpirun), and
// the parallel efficiency rate(2) / (2 rate(1)); and on 1 process with 2 threads. The campaign:
// kPlants plants, kStopTime s each.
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

std::map<std::pair<int, int>, double> casesPerSecond, cpuPerCase;  // by (processes, threads)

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
    const int processes = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
    const std::pair key{processes, threads};
    const auto folder = std::filesystem::temp_directory_path() /
                        ("avcosim_campaign_bench_" + std::to_string(processes) + "_" + std::to_string(threads));
    for (auto _ : state) {
        std::filesystem::remove_all(folder);
        const double cpuBefore = childrenCpuSeconds();
        const auto start = std::chrono::steady_clock::now();
        const bool ok = runCommand({MPIEXEC, "-np", std::to_string(processes), "--oversubscribe", "--allow-run-as-root",
                                    AVCOSIM_EXE, "campaign", "--samples", std::to_string(kPlants), "--stop-time",
                                    kStopTime, "--threads", std::to_string(threads), "--output", folder.string()});
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!ok) {
            state.SkipWithError("avcosim campaign failed");
            break;
        }
        state.SetIterationTime(seconds);
        casesPerSecond[key] = kCases / seconds;
        state.counters["cases_per_s"] = kCases / seconds;
        state.counters["s_per_case"] = seconds / kCases;
        // CPU per case: what the cases cost whatever else the machine runs.
        cpuPerCase[key] = (childrenCpuSeconds() - cpuBefore) / kCases;
        state.counters["cpu_s_per_case"] = cpuPerCase[key];
    }
    std::filesystem::remove_all(folder);
}
// Arguments: processes, threads per process.
BENCHMARK(BM_Campaign)->Args({1, 1})->Args({2, 1})->Args({1, 2})->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    const std::pair one{1, 1}, twoProcesses{2, 1}, twoThreads{1, 2};
    if (casesPerSecond.contains(one) && casesPerSecond.contains(twoProcesses)) {
        std::printf("campaign of %d cases: %.2f cases/s on 1 process, %.2f on 2, parallel efficiency %.0f %%\n", kCases,
                    casesPerSecond[one], casesPerSecond[twoProcesses],
                    100.0 * casesPerSecond[twoProcesses] / (2.0 * casesPerSecond[one]));
        std::printf("CPU per case: %.3f s on 1 process, %.3f s on 2 (the work's efficiency %.0f %%)\n", cpuPerCase[one],
                    cpuPerCase[twoProcesses], 100.0 * cpuPerCase[one] / cpuPerCase[twoProcesses]);
    }
    if (casesPerSecond.contains(one) && casesPerSecond.contains(twoThreads))
        std::printf("1 process, 2 threads: %.2f cases/s, parallel efficiency %.0f %%\n", casesPerSecond[twoThreads],
                    100.0 * casesPerSecond[twoThreads] / (2.0 * casesPerSecond[one]));
    return 0;
}
