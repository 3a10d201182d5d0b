#include "master/studies/common/fmu_locator.hpp"

#include <cstdlib>
#include <stdexcept>

namespace avcosim::master {

namespace {

std::filesystem::path overridable(const char* variable, const char* built) {
    if (const char* overridden = std::getenv(variable); overridden && *overridden) return overridden;
    return built;
}

}  // namespace

std::filesystem::path fmuDirectory() { return overridable("AVCOSIM_FMU_DIR", AVCOSIM_BUILD_FMU_DIR); }

std::filesystem::path packedFmu(const std::string& modelIdentifier) {
    const auto file = fmuDirectory() / (modelIdentifier + ".fmu");
    if (!std::filesystem::exists(file))
        throw std::runtime_error("FMU not found: " + file.string() +
                                 " (build the 'fmus' target, or set AVCOSIM_FMU_DIR to the folder holding it)");
    return file;
}

std::filesystem::path robustDesignDirectory() {
    const auto folder = overridable("AVCOSIM_ROBUST_DESIGN_DIR", AVCOSIM_BUILD_ROBUST_DESIGN_DIR);
    if (!std::filesystem::exists(folder / "designs.json"))
        throw std::runtime_error("robust designs not found: " + (folder / "designs.json").string() +
                                 " (build the 'robust_designs' target, or set AVCOSIM_ROBUST_DESIGN_DIR to the "
                                 "folder avcosim-robust-design wrote)");
    return folder;
}

std::filesystem::path plantStructureFile(const std::string& name) {
    return std::filesystem::path(AVCOSIM_PLANT_RESOURCES) / (name + ".urdf");
}

}  // namespace avcosim::master
