// The co-simulated loop of the adaptive study at 1600 Hz (ThreeCartPlant, DisturbanceSource and
// the controller's unit, Gauss-Seidel, as the study runs it), for each controller of the study, in
// one run: time per sample of
//  - master+csv: the master's loop, recording to memory and to the CSV as the study does;
//  - master: the same, memory only;
//  - direct: the same packed units stepped by a hand-written loop on their fmi2 functions;
//  - core: the controller's core filter alone on FIR models of the paths (no plant, no unit; the
//    study's own figure, wall time of the controller's calls);
// the ratios master/direct (the master's own cost) and master+csv/core, and the real-time factor
// of master+csv; each figure the fastest of three runs. Only the step loop is timed (loading and
// initialising the units are left out); the secondary and coupling estimates are the plant model's
// true responses. Then the peak resident memory of the process before and after one run ten times
// as long, against what that run keeps in memory: nothing else should grow with the length of a
// run. Figures are printed, not asserted.
#include "bench/adaptive/true_path_file.hpp"
#include "bench/master/step_loop_timing.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/adaptive/control_loops.hpp"
#include "master/studies/common/control_cases.hpp"
#include "master/studies/common/plant_paths.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

using namespace avcosim::master;
using namespace avcosim::master::adaptive_study;

namespace {

constexpr std::size_t kSecondaryTaps = 800, kCouplingTaps = 1600, kModelTaps = 800;
constexpr int kNoiseSeed = 11;
constexpr int kRepeats = 3;

TimeGrid gridOf(const RunRequest& request) {
    return TimeGrid(request.experiment.startTime.value_or(0.0), request.experiment.stopTime.value(),
                    request.experiment.stepSize.value());
}

// The controller's core filter alone, on FIR models of the four paths (the study's FIR loop).
double coreSecondsPerSample(const ControlCase& c, const LoopTiming& timing) {
    const auto response = [](const std::string& key, std::size_t taps) {
        return trueImpulseResponse(plantPath(key), taps);
    };
    const FirPlant plant{response("primary", kModelTaps), response("secondary", kModelTaps),
                         response("coupling", kModelTaps), response("image", kModelTaps)};
    const PathEstimates estimates{response("secondary", kSecondaryTaps), response("coupling", kCouplingTaps)};
    return runFirLoop(c, plant, estimates, timing, kNoiseSeed).secondsPerSample;
}

}  // namespace

int main() {
    const auto folder = std::filesystem::temp_directory_path() / "avcosim_adaptive_loop_bench";
    std::filesystem::create_directories(folder);
    const std::string secondary = avcosim::bench::writeTruePathFile(folder, "secondary", kSecondaryTaps);
    const std::string coupling = avcosim::bench::writeTruePathFile(folder, "coupling", kCouplingTaps);
    const LoopTiming timing{20.0, 2.0};  // 32 000 steps, controller enabled after 2 s
    const double period = 1.0 / avcosim::adaptive::studySampleRate;
    std::printf("microseconds per 1/1600 s sample (step loop only)\n");
    std::printf("%-18s %10s %8s %8s %8s %14s %13s %9s %s\n", "controller", "master+csv", "master", "direct", "core",
                "master/direct", "master+csv/core", "realtime", "values");
    for (const ControlCase& c : controlCases(5)) {
        try {
            const SystemDescription system =
                continuousLoopSystem(folder, c.key, c, timing, secondary, coupling, kNoiseSeed);
            const RunRequest request = continuousLoopRequest(folder, c.key, timing);
            const TimeGrid grid = gridOf(request);
            // The fastest of a few runs of each: the machine is shared, and interference only adds.
            double withCsv = 1e9, inMemory = 1e9, directPerStep = 1e9, core = 1e9;
            bool same = true;
            for (int repeat = 0; repeat < kRepeats; ++repeat) {
                const auto csvRun = avcosim::bench::timeMasterLoop(system, grid, request.algorithm,
                                                                   request.recorded, request.output);
                const auto memoryRun = avcosim::bench::timeMasterLoop(system, grid, request.algorithm,
                                                                      request.recorded, std::nullopt);
                avcosim::bench::DirectUnitLoop direct(system, memoryRun.steppingOrder, request.recorded);
                directPerStep = std::min(directPerStep, direct.run(grid));
                withCsv = std::min(withCsv, csvRun.secondsPerStep);
                inMemory = std::min(inMemory, memoryRun.secondsPerStep);
                core = std::min(core, coreSecondsPerSample(c, timing));
                same = same && avcosim::bench::sameValues(memoryRun.series, direct.columns()) &&
                       avcosim::bench::sameValues(csvRun.series, direct.columns());
            }
            std::printf("%-18s %10.2f %8.2f %8.2f %8.2f %14.2f %15.2f %8.0fx %s\n", c.key.c_str(),
                        withCsv * 1e6, inMemory * 1e6, directPerStep * 1e6, core * 1e6, inMemory / directPerStep,
                        withCsv / core, period / withCsv, same ? "identical" : "DIFFER");
        } catch (const std::exception& e) {
            std::printf("%-18s failed: %s\n", c.key.c_str(), e.what());
        }
    }

    // Memory: the FxLMS loop over 200 s (320 000 steps) with the CSV, as the study records it.
    const ControlCase fxlms = controlCases(5).front();
    const LoopTiming longTiming{200.0, 2.0};
    const SystemDescription system =
        continuousLoopSystem(folder, fxlms.key, fxlms, longTiming, secondary, coupling, kNoiseSeed);
    const RunRequest request = continuousLoopRequest(folder, fxlms.key, longTiming);
    const double before = avcosim::bench::peakResidentMiB();
    const auto run = avcosim::bench::timeMasterLoop(system, gridOf(request), request.algorithm, request.recorded,
                                                    request.output);
    const double recordedMiB =
        double(run.series.rows() * (run.series.names().size() + 1) * sizeof(double)) / (1024.0 * 1024.0);
    std::printf("\npeak resident memory: %.1f MiB before, %.1f MiB after a %s run of %zu points that keeps "
                "%.1f MiB in memory (growth %.1f MiB)\n",
                before, avcosim::bench::peakResidentMiB(), fxlms.key.c_str(), run.series.rows(), recordedMiB,
                avcosim::bench::peakResidentMiB() - before);
    std::filesystem::remove_all(folder);
}
