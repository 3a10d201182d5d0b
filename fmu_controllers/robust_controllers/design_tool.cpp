// avcosim-robust-design: designs the robust study's controllers on the structure given and writes
// each in the LtiController format (inputs am2, am3; output u) as <key>.json in the output folder.
// Run at build time to give each controller unit its default resource; FMI-free.
#include "lti/state_space_json.hpp"
#include "model/structure_loader.hpp"
#include "robust_problem/analysis_grid.hpp"
#include "robust_problem/generalized_plant.hpp"
#include "robust_problem/robust_designs.hpp"
#include "robust_problem/uncertain_plant.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>

namespace {

using namespace avcosim;

void printDkLog(const robust::DkResult& dk) {
    for (const auto& step : dk.log)
        std::printf("  DK %d: complex mu %.4f at %.3g rad/s, mixed mu %.4f, gamma %.4f, %d states, fit error %.3f, %.1f s\n",
                    step.iteration, step.muPeak, step.muPeakFrequency, step.mixedMuPeak, step.gamma,
                    step.controllerOrder, step.scalingFitError, step.seconds);
    std::printf("  DK stopped: %s\n", dk.stopReason.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Designs the controllers of the robust study and writes them as state-space JSON"};
    std::string structureFile, design = "hinf", outputDir;
    app.add_option("--structure", structureFile, "URDF structure of the plant (robust_study.urdf)")->required();
    app.add_option("--design", design, "hinf, or mu (mu_complex, mu_mixed, reduced, mu_force_terms, mu_mixed_force_terms and reduced_force_terms, by DK iteration)")
        ->check(CLI::IsMember({"hinf", "mu"}));
    app.add_option("--output-dir", outputDir, "folder to write <design>.json into")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const plant::Structure structure = plant::loadStructure(structureFile);
        const lti::StateSpace P = robust_problem::generalizedPlant(structure);
        std::vector<robust_problem::StudyController> controllers;
        if (design == "hinf") {
            const robust_problem::HinfDesign hinf = robust_problem::designHinf(P);
            controllers.push_back({"hinf", "H-infinity", "HinfController", hinf.controller, hinf.seconds});
        } else {
            using robust_problem::AccelerationModel;
            const robust::UncertainSystem tied =
                robust_problem::uncertainGeneralizedPlant(structure, robust_problem::studyParameters());
            const robust::UncertainSystem tiedWithForceTerms = robust_problem::uncertainGeneralizedPlant(
                structure, robust_problem::studyParameters(), robust_problem::SensorNoise::Independent,
                AccelerationModel::WithForceTerms);
            const robust_problem::RobustDesigns designs =
                robust_problem::designRobustControllers(P, tied, tiedWithForceTerms, robust_problem::analysisGrid(P));
            for (const auto& run : designs.dkRuns) {
                std::printf("  %s:\n", run.key.c_str());
                printDkLog(run.result);
                if (!run.failure.empty()) throw std::runtime_error("DK iteration of " + run.key + " failed: " + run.failure);
            }
            for (const auto& reduction : designs.reductions)
                std::printf("  %s: order %d of %s (%s)\n", reduction.key.c_str(), reduction.order, reduction.of.c_str(),
                            reduction.choice.c_str());
            for (const auto& c : designs.controllers)
                if (c.key != "hinf") controllers.push_back(c);
        }
        std::filesystem::create_directories(outputDir);
        for (const auto& c : controllers) {
            const std::filesystem::path file = std::filesystem::path(outputDir) / (c.key + ".json");
            lti::writeStateSpaceJson(c.controller, file);
            std::printf("%s: %s, %ld states, %.3f s -> %s\n", c.key.c_str(), c.title.c_str(),
                        static_cast<long>(c.controller.states()), c.seconds, file.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "avcosim-robust-design: %s\n", e.what());
        return 1;
    }
    return 0;
}
