// avcosim-robust-design: designs the robust study's controllers on the structure given and writes
// each in the LtiController format (inputs am2, am3; output u) as <key>.json in the output folder,
// with designs.json and design_run.json, the record the robust study reads (design_record.hpp),
// which names the unit each design is packed into. --threads (else AVCOSIM_THREADS, else every
// core) sets the threads of the frequency sweeps: the designs do not depend on it. Run at build
// time to give each controller unit its default resource; FMI-free.
#include "core/plant/structure_loader.hpp"
#include "core/robust/parallel_for.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/design_record.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/robust_designs.hpp"
#include "core/robust_problem/uncertain_plant.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace {

using namespace avcosim;

// The unit each design is packed into as its default controllerFile <key>.json (CMakeLists.txt).
std::string unitOf(const std::string& key) {
    static const std::map<std::string, std::string> units{
        {"hinf", "HinfController"},
        {"mu_complex", "MuController"},
        {"mu_mixed", "MixedMuController"},
        {"reduced", "MixedMuReducedController"},
        {"mu_force_terms", "MuForceTermsController"},
        {"mu_mixed_force_terms", "MixedMuForceTermsController"},
        {"reduced_force_terms", "MixedMuForceTermsReducedController"}};
    const auto it = units.find(key);
    if (it == units.end()) throw std::logic_error("no unit packs the design '" + key + "'");
    return it->second;
}

void nameUnits(robust_problem::RobustDesigns& designs) {
    for (auto& c : designs.controllers) c.unitName = unitOf(c.key);
    for (auto& run : designs.dkRuns) run.unitName = unitOf(run.key);
    for (auto& reduction : designs.reductions) reduction.unitName = unitOf(reduction.key);
}

void printDkLog(const robust::DkResult& dk) {
    for (const auto& step : dk.log)
        std::printf("  DK %d: complex mu %.4f at %.3g rad/s, mixed mu %.4f, gamma %.4f, %d states, fit error %.3f, %.1f s\n",
                    step.iteration, step.muPeak, step.muPeakFrequency, step.mixedMuPeak, step.gamma,
                    step.controllerOrder, step.scalingFitError, step.seconds);
    std::printf("  DK stopped: %s\n", dk.stopReason.c_str());
}

void printLibraries(const robust::NumericalLibraries& l, std::size_t threads) {
    std::printf("  BLAS %s, LAPACK %s, SLICOT %s, DSDP %s, libm %s (%s); %zu thread%s\n", l.blas.c_str(),
                l.lapack.c_str(), l.slicot.c_str(), l.dsdp.c_str(), l.libm.c_str(),
                l.fmaAndAvx2 ? "CPU with FMA and AVX2" : "CPU without FMA and AVX2", threads, threads == 1 ? "" : "s");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Designs the controllers of the robust study and writes them as state-space JSON, with the record "
                 "of how they were made (designs.json)"};
    std::string structureFile, outputDir;
    app.add_option("--structure", structureFile, "URDF structure of the plant (robust_study.urdf)")->required();
    app.add_option("--output-dir", outputDir,
                   "folder to write designs.json, design_run.json and <key>.json into (hinf, mu_complex, mu_mixed, reduced, "
                   "mu_force_terms, mu_mixed_force_terms, reduced_force_terms)")
        ->required();
    std::size_t threads = 0;
    app.add_option("--threads", threads, "threads of the frequency sweeps (default: AVCOSIM_THREADS, else every core)")
        ->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);
    try {
        robust::setParallelThreads(threads);
        printLibraries(robust::numericalLibraries(), robust::parallelThreads());
        using robust_problem::AccelerationModel;
        const plant::Structure structure = plant::loadStructure(structureFile);
        const lti::StateSpace P = robust_problem::generalizedPlant(structure);
        const robust::UncertainSystem tied =
            robust_problem::uncertainGeneralizedPlant(structure, robust_problem::studyParameters());
        const robust::UncertainSystem tiedWithForceTerms = robust_problem::uncertainGeneralizedPlant(
            structure, robust_problem::studyParameters(), robust_problem::SensorNoise::Independent,
            AccelerationModel::WithForceTerms);
        robust_problem::RobustDesigns designs =
            robust_problem::designRobustControllers(P, tied, tiedWithForceTerms, robust_problem::analysisGrid(P));
        nameUnits(designs);
        for (const auto& run : designs.dkRuns) {
            std::printf("  %s:\n", run.key.c_str());
            printDkLog(run.result);
            if (!run.failure.empty()) throw std::runtime_error("DK iteration of " + run.key + " failed: " + run.failure);
        }
        for (const auto& reduction : designs.reductions)
            std::printf("  %s: order %d of %s (%s)\n", reduction.key.c_str(), reduction.order, reduction.of.c_str(),
                        reduction.choice.c_str());
        robust_problem::writeDesignRecord(designs, outputDir);
        for (const auto& c : designs.controllers)
            std::printf("%s: %s, %ld states, %.3f s -> %s\n", c.key.c_str(), c.title.c_str(),
                        static_cast<long>(c.controller.states()), c.seconds,
                        (std::filesystem::path(outputDir) / (c.key + ".json")).c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "avcosim-robust-design: %s\n", e.what());
        return 1;
    }
    return 0;
}
