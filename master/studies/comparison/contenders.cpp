#include "master/studies/comparison/contenders.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/comparison_design/sampled_loop.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/plant_paths.hpp"

namespace avcosim::master::comparison {

namespace {

constexpr double kFs = adaptive::studySampleRate;

RobustDesign designRobust(const plant::Structure& structure, const std::filesystem::path& folder,
                          const comparison_design::WidebandWeights& weights) {
    RobustDesign d;
    d.hinf = comparison_design::designWidebandHinf(structure, weights);
    d.sampledLoopRadius = comparison_design::sampledLoopSpectralRadius(
        plant::plantModel(structure), "u", {"a1", "a2"}, d.hinf.controller, 1.0 / kFs);
    d.controllerFile = (folder / "robust_controller.json").string();
    lti::writeStateSpaceJson(d.hinf.controller, d.controllerFile);
    return d;
}

std::string pathFile(const std::filesystem::path& folder, const std::string& key, const std::vector<double>& taps) {
    const auto file = folder / (key + "_exact.json");
    adaptive::writeFirFile(file, {taps, kFs});
    return file.string();
}

}  // namespace

Contenders designContenders(const std::filesystem::path& folder, const comparison_design::WidebandWeights& weights,
                            double enableTime) {
    const plant::Structure structure = plant::loadStructure(plantStructureFile("adaptive_study"));
    RobustDesign design = designRobust(structure, folder, weights);
    PathEstimates paths{trueImpulseResponse(plantPath("secondary"), kExactPathTaps),
                        trueImpulseResponse(plantPath("coupling"), kExactPathTaps)};
    ComparedController robust = robustController(design.controllerFile, enableTime);
    ComparedController adaptive = adaptiveController(pathFile(folder, "secondary", paths.secondary),
                                                     pathFile(folder, "coupling", paths.coupling), enableTime);
    return {std::move(design), std::move(paths), std::move(robust), std::move(adaptive)};
}

}  // namespace avcosim::master::comparison
