#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"

#include <string_view>

namespace avcosim::controllers {

std::string pathFileDescription(const std::string& what, const std::string& defaultFile, const char* path,
                                const std::string& emptyMeaning) {
    std::string text = "FIR file of the " + what + " (relative to resources/ or absolute; ";
    if (defaultFile.empty()) text += "empty, the default: " + emptyMeaning;
    else text += "default " + defaultFile + (emptyMeaning.empty() ? "" : "; empty: " + emptyMeaning);
    text += "). resources/ holds the adaptive-study plant's ";
    std::string files;
    for (const ShippedPathEstimate& e : kShippedPathEstimates) {
        if (std::string_view(e.path) != path) continue;
        if (files.empty()) text += std::string(e.path) + " path " + e.input + " -> am" + (e.acceleration + 1) +
                                   " identified by NLMS: ";
        else files += ", ";
        files += std::string(e.file) + " (" + std::to_string(e.length) + " taps)";
    }
    return text + files;
}

}  // namespace avcosim::controllers
