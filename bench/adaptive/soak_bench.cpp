// Long runs: the adaptive study's co-simulated loop (ThreeCartPlant, DisturbanceSource and each
// controller's unit through the master, Gauss-Seidel at 1600 Hz) for 10^7 steps each, recording
// one column to an observer that keeps nothing, with the process's resident memory read every
// 10^6 steps. Flat figures mean that nothing in the units or the master grows with the length of
// a run. Printed, not asserted. An argument gives another number of steps.
#include "bench/adaptive/true_path_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "master/stepping/co_simulation.hpp"
#include "master/studies/adaptive/control_loops.hpp"
#include "master/studies/common/control_cases.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

using namespace avcosim::master;
using namespace avcosim::master::adaptive_study;

namespace {

constexpr int kSamples = 10;  // memory readings per run

// Counts points and reads /proc/self/statm through a descriptor opened before the run, so that
// the step loop allocates nothing for it.
class ResidentMemorySampler final : public Observer {
public:
    explicit ResidentMemorySampler(std::int64_t every) : every_(every) {}
    ~ResidentMemorySampler() override {
        if (fd_ >= 0) ::close(fd_);
    }
    void runStarting(std::span<const std::string>, std::int64_t) override {
        fd_ = ::open("/proc/self/statm", O_RDONLY);
        if (fd_ < 0) throw std::runtime_error("cannot open /proc/self/statm");
    }
    void pointObserved(double, std::span<const double>) override {
        if (++points_ % every_ == 0 && taken_ < kSamples) mib_[taken_++] = residentMiB();
    }
    void runEnded() override {}

    std::span<const double> readings() const { return {mib_.data(), static_cast<std::size_t>(taken_)}; }

private:
    double residentMiB() const {
        std::array<char, 128> text{};
        if (::pread(fd_, text.data(), text.size() - 1, 0) <= 0) return -1.0;
        long size = 0, resident = 0;
        std::sscanf(text.data(), "%ld %ld", &size, &resident);
        return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    std::int64_t every_, points_ = 0;
    int fd_ = -1, taken_ = 0;
    std::array<double, kSamples> mib_{};
};

}  // namespace

int main(int argc, char** argv) {
    const std::int64_t steps = argc > 1 ? std::atoll(argv[1]) : 10'000'000;
    if (steps < kSamples) {
        std::fprintf(stderr, "soak_bench: give at least %d steps\n", kSamples);
        return 2;
    }
    const auto folder = std::filesystem::temp_directory_path() / "avcosim_soak_bench";
    std::filesystem::create_directories(folder);
    const std::string secondary = avcosim::bench::writeTruePathFile(folder, "secondary", 1600);
    const std::string coupling = avcosim::bench::writeTruePathFile(folder, "coupling", 1600);
    const double period = 1.0 / avcosim::adaptive::studySampleRate;
    const LoopTiming timing{double(steps) * period, 2.0};
    std::printf("%lld steps of 1/1600 s per controller; resident memory (MiB) every %lld steps\n",
                static_cast<long long>(steps), static_cast<long long>(steps / kSamples));
    for (const ControlCase& c : controlCases(5)) {
        try {
            const SystemDescription system = continuousLoopSystem(folder, c.key, c, timing, secondary, coupling, 11);
            CoSimulation simulation(system, {.algorithm = Algorithm::GaussSeidel, .recorded = {"plant.am2"}});
            ResidentMemorySampler sampler(steps / kSamples);
            Observer* observers[] = {&sampler};
            const auto start = std::chrono::steady_clock::now();
            simulation.run(TimeGrid(0.0, timing.stopTime, period), observers);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("%-18s %7.1f s, %5.2f us/step:", c.key.c_str(), seconds, seconds / double(steps) * 1e6);
            for (const double mib : sampler.readings()) std::printf(" %.1f", mib);
            std::printf("\n");
        } catch (const std::exception& e) {
            std::printf("%-18s failed: %s\n", c.key.c_str(), e.what());
        }
    }
    std::filesystem::remove_all(folder);
}
