// avcosim-path-estimates: identifies the paths of the adaptive-study plant by NLMS (the study's
// Annex B settings, shipped_path_estimates.hpp) and writes each as an FIR file (sample rate 1600 Hz)
// in the output folder. Run at build time to give the adaptive controller units their default
// path estimates; FMI-free.
#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "fmu_controllers/adaptive_common/sampled_path_identification.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"
#include "core/lti/held_pulse_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>

int main(int argc, char** argv) {
    using namespace avcosim;
    CLI::App app{"Identifies the adaptive-study plant's paths by NLMS and writes the FIR files the adaptive "
                 "controller units ship"};
    std::string structureFile, outputDir;
    app.add_option("--structure", structureFile, "URDF structure of the plant (adaptive_study.urdf)")->required();
    app.add_option("--output-dir", outputDir, "folder to write the FIR files into")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const lti::StateSpace plant = plant::plantModel(plant::loadStructure(structureFile));
        std::filesystem::create_directories(outputDir);
        for (const controllers::ShippedPathEstimate& e : controllers::kShippedPathEstimates) {
            const lti::StateSpace path = lti::selectSignals(plant, {e.acceleration}, {e.input});
            const auto estimate = controllers::identifySampledPath(
                path, {.length = e.length, .samples = e.samples, .stepSize = e.stepSize});
            const auto file = std::filesystem::path(outputDir) / e.file;
            adaptive::writeFirFile(file, {estimate, adaptive::studySampleRate});
            // Against the exact response: its first `length` taps, and 8 times as many.
            const double period = 1.0 / adaptive::studySampleRate;
            const double truncatedDb = adaptive::misalignmentDb(estimate, lti::heldPulseResponse(path, period, e.length));
            const double fullDb = adaptive::misalignmentDb(estimate, lti::heldPulseResponse(path, period, 8 * e.length));
            std::printf("%s: %s path %s -> %s, %zu taps from %zu samples (mu %g): misalignment %.1f dB against "
                        "the exact response's first %zu taps, %.1f dB against its first %zu\n",
                        file.c_str(), e.path, e.input, e.acceleration, e.length, e.samples, e.stepSize, truncatedDb, e.length, fullDb,
                        8 * e.length);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "avcosim-path-estimates: %s\n", e.what());
        return 1;
    }
    return 0;
}
