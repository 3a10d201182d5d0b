#include "studies/fmu_locator.hpp"

#include <cstdlib>
#include <stdexcept>

namespace avcosim::master {

std::filesystem::path fmuDirectory() {
    if (const char* overridden = std::getenv("AVCOSIM_FMU_DIR"); overridden && *overridden) return overridden;
    return AVCOSIM_BUILD_FMU_DIR;
}

std::filesystem::path packedFmu(const std::string& modelIdentifier) {
    const auto file = fmuDirectory() / (modelIdentifier + ".fmu");
    if (!std::filesystem::exists(file))
        throw std::runtime_error("FMU not found: " + file.string() +
                                 " (build the 'fmus' target, or set AVCOSIM_FMU_DIR to the folder holding it)");
    return file;
}

}  // namespace avcosim::master
