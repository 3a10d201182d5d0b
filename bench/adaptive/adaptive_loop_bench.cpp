// The whole co-simulated loop of the adaptive study at 1600 Hz as a real-time factor: the
// ThreeCartPlant, DisturbanceSource and controller units run by the master (Gauss-Seidel, CSV
// record included) for each controller of the study, the secondary and coupling estimates being
// the plant model's true responses. Figures are printed, not asserted.
#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/adaptive/control_loops.hpp"
#include "master/studies/common/control_cases.hpp"
#include "master/studies/common/plant_paths.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

using namespace avcosim::master;
using namespace avcosim::master::adaptive_study;

namespace {
std::string writeTrueResponse(const std::filesystem::path& folder, const std::string& key, std::size_t taps) {
    const auto file = folder / (key + ".json");
    avcosim::adaptive::writeFirFile(file, {trueImpulseResponse(plantPath(key), taps),
                                           avcosim::adaptive::studySampleRate});
    return file.string();
}
}  // namespace

int main() {
    const auto folder = std::filesystem::temp_directory_path() / "avcosim_adaptive_loop_bench";
    std::filesystem::create_directories(folder);
    const std::string secondary = writeTrueResponse(folder, "secondary", 800);
    const std::string coupling = writeTrueResponse(folder, "coupling", 1600);
    const LoopTiming timing{20.0, 2.0};  // 32 000 steps, controller enabled after 2 s
    std::printf("%-22s %14s %16s\n", "controller", "us per step", "real-time factor");
    for (const ControlCase& c : controlCases(5)) {
        try {
            const LoopRecord r = runContinuousLoop(folder, c.key, c, timing, secondary, coupling, 11);
            const double period = 1.0 / avcosim::adaptive::studySampleRate;
            std::printf("%-22s %14.2f %16.1f\n", c.key.c_str(), r.secondsPerSample * 1e6, period / r.secondsPerSample);
        } catch (const std::exception& e) {
            std::printf("%-22s failed: %s\n", c.key.c_str(), e.what());
        }
    }
    std::filesystem::remove_all(folder);
}
